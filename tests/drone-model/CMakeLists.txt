add_executable(drone_model_tests drone_model_test.cpp)
target_link_libraries(drone_model_tests PRIVATE tandem_drone_model tandem_ardrone Catch2::Catch2WithMain)
tandem_hosted(drone_model_tests)
tandem_catch_tests(drone_model_tests "host:drone-model:")
