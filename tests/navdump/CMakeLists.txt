add_executable(navdump_tests navdump_test.cpp)
target_link_libraries(navdump_tests PRIVATE tandem_navdump Catch2::Catch2WithMain)
target_compile_definitions(navdump_tests PRIVATE TANDEM_FIXTURE_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures"
  TANDEM_CLI_BIN="$<TARGET_FILE:tandem>")
add_dependencies(navdump_tests tandem)
tandem_hosted(navdump_tests)
tandem_catch_tests(navdump_tests "host:navdump:")
