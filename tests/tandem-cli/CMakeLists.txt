# The tandem program as a whole: verb list, exit codes, `tandem bench`.
add_executable(tandem_cli_tests cli_test.cpp)
target_link_libraries(tandem_cli_tests PRIVATE nlohmann_json::nlohmann_json Catch2::Catch2WithMain)
target_compile_definitions(tandem_cli_tests PRIVATE TANDEM_BIN="$<TARGET_FILE:tandem>"
  TANDEM_PROJECT_VERSION="${PROJECT_VERSION}")
# A real benchmark program for `tandem bench` to run (benchmarks are otherwise built by
# `make bench` only).
add_dependencies(tandem_cli_tests tandem bench_pose_accuracy)
if(TANDEM_CROSS)
  # avr-run on the real leader firmware, whose UART0 carries binary protocol frames.
  target_compile_definitions(tandem_cli_tests PRIVATE TANDEM_LEADER_ELF="${TANDEM_SUB_AVR}/leader.elf")
  add_dependencies(tandem_cli_tests sub-avr)
endif()
tandem_hosted(tandem_cli_tests)
tandem_catch_tests(tandem_cli_tests "host:tandem-cli:")
