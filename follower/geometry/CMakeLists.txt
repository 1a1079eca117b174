# Marker pattern, camera mount and frame conventions (+ YAML loaders).
add_library(tandem_geometry STATIC src/marker_pattern.cpp src/geometry_yaml.cpp)
target_include_directories(tandem_geometry PUBLIC include)
target_link_libraries(tandem_geometry PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
tandem_hosted(tandem_geometry)
