add_executable(render_tests renderer_test.cpp sphere_projection_test.cpp scenario_grid_test.cpp
  region_test.cpp)
target_link_libraries(render_tests PRIVATE tandem_render Catch2::Catch2WithMain)
tandem_hosted(render_tests)
tandem_catch_tests(render_tests "host:render:")
