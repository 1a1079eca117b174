# The follower's pure core: control, supervisor, config, pipeline, closed loop on the
# drone model.
add_executable(follower_step_response step_response_main.cpp)
target_link_libraries(follower_step_response PRIVATE tandem_follower_pipeline tandem_drone_model
                                                     tandem_ardrone)
tandem_hosted(follower_step_response)

add_executable(follower_tests control_test.cpp supervisor_test.cpp config_test.cpp closed_loop_test.cpp
                              pipeline_test.cpp detector_config_test.cpp identification_test.cpp)
target_link_libraries(follower_tests PRIVATE tandem_follower_pipeline tandem_drone_model tandem_render
                                             tandem_ardrone Catch2::Catch2WithMain)
# The path only where it is read: the other objects compile the same in every checkout.
set_property(SOURCE config_test.cpp identification_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TANDEM_FOLLOWER_YAML="${PROJECT_SOURCE_DIR}/follower/config/follower.yaml")
tandem_hosted(follower_tests)
tandem_catch_tests(follower_tests "host:follower:")

# Replaces the global operator new to prove the per-frame path never allocates.
add_executable(follower_alloc_tests alloc_test.cpp)
target_link_libraries(follower_alloc_tests PRIVATE tandem_alloc_counter tandem_follower_pipeline tandem_render
                                                   Catch2::Catch2WithMain)
tandem_hosted(follower_alloc_tests)
tandem_catch_tests(follower_alloc_tests "host:follower:")

# bench_follower (make bench): time and callgrind instructions per frame of the whole path.
add_executable(bench_follower bench_follower.cpp)
target_link_libraries(bench_follower PRIVATE tandem_follower_pipeline tandem_render)
tandem_add_bench(bench_follower)
