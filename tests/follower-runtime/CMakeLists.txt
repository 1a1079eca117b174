# The follower program's runtime: camera sources through their seams (fake V4L2 device,
# fake libdc1394), replay, the simulation socket with its writer, the serial link.
add_executable(follower_runtime_tests v4l2_source_test.cpp iidc_source_test.cpp sources_test.cpp
                                      serial_link_test.cpp)
target_link_libraries(follower_runtime_tests PRIVATE tandem_follower_runtime tandem_sim_frames
                      Catch2::Catch2WithMain util)
tandem_hosted(follower_runtime_tests)
tandem_catch_tests(follower_runtime_tests "host:follower-runtime:")
