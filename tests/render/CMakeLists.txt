add_executable(render_tests renderer_test.cpp sphere_projection_test.cpp scenario_grid_test.cpp
  region_test.cpp)
target_link_libraries(render_tests PRIVATE tandem_render Catch2::Catch2WithMain)
tandem_hosted(render_tests)
tandem_catch_tests(render_tests "host:render:")

# bench_render (make bench): the renderer alone on scenario-grid frames, ms per frame and
# a checksum of the frames (a speed change must keep it).
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE tandem_render)
tandem_add_bench(bench_render)
