# tandem send / monitor / param's port options on plain ptys and socat pty pairs (the one
# serial layer, tandem_posix: termios needs no modem lines, so no shim or preload).
add_executable(serial_tools_tests serial_tools_test.cpp uart_text_test.cpp)
target_link_libraries(serial_tools_tests PRIVATE tandem_serial_tools tandem_test_support Catch2::Catch2WithMain util)
# The path only where it is read: the other objects compile the same in every checkout.
set_property(SOURCE serial_tools_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TANDEM_CLI_BIN="$<TARGET_FILE:tandem>")
add_dependencies(serial_tools_tests tandem)
tandem_hosted(serial_tools_tests)
tandem_catch_tests(serial_tools_tests "host:serial-tools:")
