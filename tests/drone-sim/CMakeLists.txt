add_executable(drone_sim_tests drone_emulator_test.cpp)
target_link_libraries(drone_sim_tests PRIVATE tandem_drone_sim Catch2::Catch2WithMain)
tandem_hosted(drone_sim_tests)
tandem_catch_tests(drone_sim_tests "host:drone-sim:")
