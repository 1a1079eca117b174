add_executable(pose_tests
  polynomial_roots_test.cpp p3p_test.cpp p3p_degenerate_test.cpp sphere_projection_test.cpp
  relative_pose_test.cpp pose_estimator_test.cpp ding_p3p_test.cpp)
target_link_libraries(pose_tests PRIVATE tandem_pose tandem_test_support Catch2::Catch2WithMain)
tandem_hosted(pose_tests)
tandem_catch_tests(pose_tests "host:pose:")

# tandem pose end to end on frames from tandem render, and its error handling.
add_executable(pose_cli_tests pose_cli_test.cpp)
target_link_libraries(pose_cli_tests PRIVATE nlohmann_json::nlohmann_json Catch2::Catch2WithMain)
target_compile_definitions(pose_cli_tests PRIVATE TANDEM_BIN="$<TARGET_FILE:tandem>"
                                                  TANDEM_CONFIG_DIR="${PROJECT_SOURCE_DIR}/follower/config")
add_dependencies(pose_cli_tests tandem)
tandem_hosted(pose_cli_tests)
tandem_catch_tests(pose_cli_tests "host:pose:")

# The P3P benchmark (make bench). OpenCV is an optional baseline only: found quietly,
# linked into this program alone, never into a follower library.
add_executable(bench_p3p bench_p3p.cpp)
target_link_libraries(bench_p3p PRIVATE tandem_pose)
tandem_add_bench(bench_p3p)
find_package(OpenCV QUIET COMPONENTS core calib3d)
if(OpenCV_FOUND)
  target_compile_definitions(bench_p3p PRIVATE TANDEM_HAVE_OPENCV=1)
  target_include_directories(bench_p3p SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(bench_p3p PRIVATE ${OpenCV_LIBS})
endif()
