add_executable(pose_tests
  polynomial_roots_test.cpp p3p_test.cpp p3p_degenerate_test.cpp sphere_projection_test.cpp
  relative_pose_test.cpp pose_estimator_test.cpp)
target_link_libraries(pose_tests PRIVATE tandem_pose tandem_pose_synthetic Catch2::Catch2WithMain)
tandem_hosted(pose_tests)
tandem_catch_tests(pose_tests "host:pose:")
