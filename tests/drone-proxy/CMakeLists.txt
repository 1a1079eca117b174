# drone-proxy: the core in simulated time against the emulator core.
add_executable(drone_proxy_tests proxy_core_test.cpp)
target_link_libraries(drone_proxy_tests PRIVATE tandem_proxy_core tandem_drone_sim Catch2::Catch2WithMain)
tandem_hosted(drone_proxy_tests)
catch_discover_tests(drone_proxy_tests TEST_PREFIX "host:drone-proxy:" PROPERTIES LABELS host)
