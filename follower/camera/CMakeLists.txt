# The camera model (pinhole + plumb_bob distortion) and its camera_info YAML parser.
add_library(tandem_camera STATIC src/camera_model.cpp src/camera_info_yaml.cpp)
target_include_directories(tandem_camera PUBLIC include)
target_link_libraries(tandem_camera PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
tandem_hosted(tandem_camera)
