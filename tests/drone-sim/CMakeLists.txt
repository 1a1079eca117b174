add_executable(drone_sim_tests drone_emulator_test.cpp)
target_link_libraries(drone_sim_tests PRIVATE tandem_drone_sim Catch2::Catch2WithMain)
tandem_hosted(drone_sim_tests)
catch_discover_tests(drone_sim_tests EXTRA_ARGS -w NoTests TEST_PREFIX "host:drone-sim:" PROPERTIES LABELS host)
