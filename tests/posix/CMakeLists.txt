# The one serial layer (posix/): baud table, open errors, stale input, timeouts, on ptys.
add_executable(posix_tests serial_port_test.cpp)
target_link_libraries(posix_tests PRIVATE tandem_posix tandem_test_support Catch2::Catch2WithMain util)
tandem_hosted(posix_tests)
tandem_catch_tests(posix_tests "host:posix:")
