# The follower program end to end: emulator + drone-proxy + follower on replayed rendered
# frames, the serial link relayed (and decoded) by the test. The same test runs the
# armhf build under qemu-arm -cpu cortex-a8 (label arm) when TANDEM_ARMHF_FOLLOWER is on.
add_executable(follower_e2e_tests follower_end_to_end_test.cpp)
target_link_libraries(follower_e2e_tests PRIVATE tandem_common tandem_render tandem_imageio
                      tandem_geometry tandem_sitl tandem_test_support Catch2::Catch2WithMain util)
target_compile_definitions(follower_e2e_tests PRIVATE
  TANDEM_FOLLOWER_BIN="$<TARGET_FILE:follower>" TANDEM_PROXY_BIN="$<TARGET_FILE:drone-proxy>"
  TANDEM_CLI_BIN="$<TARGET_FILE:tandem>" TANDEM_CONFIG_DIR="${PROJECT_SOURCE_DIR}/follower/config")
add_dependencies(follower_e2e_tests follower drone-proxy tandem)
tandem_hosted(follower_e2e_tests)
tandem_catch_tests(follower_e2e_tests "host:follower:e2e:" REALTIME TIMEOUT 180)
if(TANDEM_CROSS AND TANDEM_ARMHF_FOLLOWER)
  foreach(name "follower on replayed frames rolls after the leader then hovers on loss and lands"
               "follower: usage and configuration errors exit 2 with one line")
    add_test(NAME "arm:follower:e2e:${name}" COMMAND follower_e2e_tests -w NoTests "${name}")
    set_tests_properties("arm:follower:e2e:${name}" PROPERTIES LABELS arm TIMEOUT 240
      ENVIRONMENT "TANDEM_FOLLOWER_CMD=qemu-arm -cpu cortex-a8 ${TANDEM_SUB_ARMHF}/follower")
  endforeach()
endif()
