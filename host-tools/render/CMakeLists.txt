# The one camera renderer: Scene (camera model + poses, leader hull + MarkerPattern,
# room and clutter, lighting, sensor, seed) -> raw Bayer / YUYV frame + ground truth.
add_library(tandem_render STATIC
  src/random.cpp
  src/sphere_projection.cpp
  src/far_field.cpp
  src/near_field.cpp
  src/sensor.cpp
  src/renderer.cpp
  src/ground_truth_json.cpp
  src/scenarios.cpp
  src/scenario_grid.cpp
)
target_include_directories(tandem_render PUBLIC include)
target_link_libraries(tandem_render PUBLIC tandem_camera tandem_geometry tandem_vision
                                            nlohmann_json::nlohmann_json Eigen3::Eigen)
tandem_hosted(tandem_render)
# Per-pixel loops: optimise (and vectorise) even in Debug builds; tests render hundreds
# of frames and the benchmark ten thousand.
target_compile_options(tandem_render PRIVATE -O3)
