# Detector + P3P against the renderer's ground truth (the paper's Table I experiment).
add_executable(pose_accuracy_tests accuracy_test.cpp)
target_link_libraries(pose_accuracy_tests PRIVATE tandem_follower_pipeline tandem_render
                                                  Catch2::Catch2WithMain)
tandem_hosted(pose_accuracy_tests)
if(TANDEM_SANITIZED)
  target_compile_definitions(pose_accuracy_tests PRIVATE TANDEM_SANITIZED)
endif()
tandem_catch_tests(pose_accuracy_tests "host:pose-accuracy:")

# bench_pose_accuracy (make bench): the same on 10 000 frames, with timings.
add_executable(bench_pose_accuracy bench_pose_accuracy.cpp)
target_link_libraries(bench_pose_accuracy PRIVATE tandem_follower_pipeline tandem_render)
tandem_add_bench(bench_pose_accuracy)
