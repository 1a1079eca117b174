# tandem deploy against loopback stand-ins (pyftpdlib FTP, a /bin/sh telnetd stand-in).
add_executable(deploy_tests deploy_test.cpp)
target_link_libraries(deploy_tests PRIVATE tandem_deploy tandem_common Catch2::Catch2WithMain util)
target_compile_definitions(deploy_tests PRIVATE TANDEM_CLI_BIN="$<TARGET_FILE:tandem>"
  TANDEM_PROXY_BIN="$<TARGET_FILE:drone-proxy>" TANDEM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(deploy_tests tandem drone-proxy)
tandem_hosted(deploy_tests)
tandem_catch_tests(deploy_tests "host:deploy:" TIMEOUT 120)
