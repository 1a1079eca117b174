# The AR.Drone emulator core (Parrot's program.elf over DroneModel), pure and
# time-driven; `tandem drone-sim` puts it behind UDP sockets.
add_library(tandem_drone_sim STATIC src/drone_emulator.cpp src/truth_wire.cpp)
target_include_directories(tandem_drone_sim PUBLIC include)
target_link_libraries(tandem_drone_sim PUBLIC tandem_drone_model tandem_ardrone)
tandem_hosted(tandem_drone_sim)
