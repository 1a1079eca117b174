# tandem deploy-follower against a real OpenSSH server on 127.0.0.1 (started by the test).
add_executable(follower_deploy_tests follower_deploy_test.cpp)
target_link_libraries(follower_deploy_tests PRIVATE tandem_follower_deploy Catch2::Catch2WithMain)
target_compile_definitions(follower_deploy_tests PRIVATE TANDEM_CLI_BIN="$<TARGET_FILE:tandem>"
  TANDEM_FOLLOWER_BIN="$<TARGET_FILE:follower>")
add_dependencies(follower_deploy_tests tandem follower)
tandem_hosted(follower_deploy_tests)
tandem_catch_tests(follower_deploy_tests "host:follower-deploy:" TIMEOUT 120)
