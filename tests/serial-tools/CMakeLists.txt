# tandem send / monitor through libserialport on ptys. The shim fakes the modem-control
# ioctls ptys lack (test-only; see the test file and docs/drone-proxy.md).
add_library(tandem_pty_ioctl_shim MODULE pty_ioctl_shim.c)
target_link_libraries(tandem_pty_ioctl_shim PRIVATE dl)
# Under ASan (asan preset) the sanitizer runtime must be the first library of the
# process, so it is preloaded ahead of the shim.
set(preload "$<TARGET_FILE:tandem_pty_ioctl_shim>")
if(TANDEM_SANITIZED AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_rt OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(preload "${asan_rt}:${preload}")
endif()
add_executable(serial_tools_tests serial_tools_test.cpp uart_text_test.cpp)
target_link_libraries(serial_tools_tests PRIVATE tandem_serial_tools Catch2::Catch2WithMain util)
target_compile_definitions(serial_tools_tests PRIVATE TANDEM_CLI_BIN="$<TARGET_FILE:tandem>"
  TANDEM_PTY_SHIM="${preload}")
add_dependencies(serial_tools_tests tandem tandem_pty_ioctl_shim)
tandem_hosted(serial_tools_tests)
tandem_catch_tests(serial_tools_tests "host:serial-tools:")
