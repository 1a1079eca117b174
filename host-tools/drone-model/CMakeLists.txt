# The one AR.Drone dynamics model (emulator, firmware-in-the-loop, closed-loop simulation).
add_library(tandem_drone_model STATIC src/drone_model.cpp)
target_include_directories(tandem_drone_model PUBLIC include)
target_link_libraries(tandem_drone_model PUBLIC tandem_ardrone)
tandem_hosted(tandem_drone_model)
