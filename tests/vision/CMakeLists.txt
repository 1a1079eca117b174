add_executable(vision_tests color_lut_test.cpp rht_test.cpp detector_test.cpp accuracy_test.cpp
                            white_balance_test.cpp pattern_test.cpp probe_filter_test.cpp
                            known_radius_test.cpp member_gap_test.cpp)
target_link_libraries(vision_tests PRIVATE tandem_vision tandem_render Catch2::Catch2WithMain)
tandem_hosted(vision_tests)
tandem_catch_tests(vision_tests "host:vision:")

# Replaces the global operator new to prove detect() and track() never allocate.
add_executable(vision_alloc_tests alloc_test.cpp)
target_link_libraries(vision_alloc_tests PRIVATE tandem_alloc_counter tandem_vision tandem_render Catch2::Catch2WithMain)
tandem_hosted(vision_alloc_tests)
tandem_catch_tests(vision_alloc_tests "host:vision:")

# The verbs end to end: render, detect, calibrate-color, and their error handling.
add_executable(vision_cli_tests cli_test.cpp)
target_link_libraries(vision_cli_tests PRIVATE nlohmann_json::nlohmann_json Catch2::Catch2WithMain)
target_compile_definitions(vision_cli_tests PRIVATE TANDEM_BIN="$<TARGET_FILE:tandem>"
                                                   TANDEM_CONFIG_DIR="${PROJECT_SOURCE_DIR}/follower/config")
add_dependencies(vision_cli_tests tandem)
tandem_hosted(vision_cli_tests)
tandem_catch_tests(vision_cli_tests "host:vision:")

# bench_vision (make bench): 10 000-frame accuracy, timings against an OpenCV reference
# pipeline (only when OpenCV is installed: scripts/bootstrap bench), callgrind counts.
add_executable(bench_vision bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE tandem_vision tandem_render)
find_package(OpenCV QUIET COMPONENTS core imgproc)
if(OpenCV_FOUND)
  target_include_directories(bench_vision SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(bench_vision PRIVATE ${OpenCV_LIBS})
  target_compile_definitions(bench_vision PRIVATE TANDEM_HAVE_OPENCV=1)
endif()
tandem_add_bench(bench_vision)

# bench_vision_grid (make bench): the built-in colour model across the scenario grid.
# --jobs N runs cells on N threads.
find_package(Threads REQUIRED)
add_executable(bench_vision_grid bench_vision_grid.cpp)
target_link_libraries(bench_vision_grid PRIVATE tandem_vision tandem_render tandem_follower_pipeline nlohmann_json::nlohmann_json Threads::Threads)
tandem_add_bench(bench_vision_grid)

# A fixed-seed sample of the scenario grid (bench_vision_grid: more frames per cell).
add_executable(vision_grid_tests grid_test.cpp pose_judge_test.cpp)
target_link_libraries(vision_grid_tests PRIVATE tandem_vision tandem_render tandem_follower_pipeline Catch2::Catch2WithMain)
tandem_hosted(vision_grid_tests)
tandem_catch_tests(vision_grid_tests "host:vision:")
