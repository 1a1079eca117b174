# tandem deploy-follower against a real OpenSSH server on 127.0.0.1 (started by the test):
# the host follower as one program, and bundled the way the board's IIDC build is
# (cmake/FollowerBundle.cmake) so that the bundle runs on this x86-64 "board".
include(${PROJECT_SOURCE_DIR}/cmake/FollowerBundle.cmake)
set(host_bundle ${CMAKE_CURRENT_BINARY_DIR}/follower-bundle)
tandem_follower_bundle(follower_host_bundle follower ${host_bundle}
                       LIB_DIRS /lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
add_executable(follower_deploy_tests follower_deploy_test.cpp)
target_link_libraries(follower_deploy_tests PRIVATE tandem_follower_deploy Catch2::Catch2WithMain)
target_compile_definitions(follower_deploy_tests PRIVATE TANDEM_CLI_BIN="$<TARGET_FILE:tandem>"
  TANDEM_FOLLOWER_BIN="$<TARGET_FILE:follower>" TANDEM_FOLLOWER_BUNDLE="${host_bundle}")
add_dependencies(follower_deploy_tests tandem follower follower_host_bundle)
tandem_hosted(follower_deploy_tests)
tandem_catch_tests(follower_deploy_tests "host:follower-deploy:" TIMEOUT 120)
