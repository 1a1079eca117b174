# drone-proxy: the core in simulated time against the emulator core.
add_executable(drone_proxy_tests proxy_core_test.cpp safety_test.cpp)
target_link_libraries(drone_proxy_tests PRIVATE tandem_proxy_core tandem_drone_sim Catch2::Catch2WithMain)
tandem_hosted(drone_proxy_tests)
tandem_catch_tests(drone_proxy_tests "host:drone-proxy:")

# End to end with real processes (emulator + proxy binary + pty). The same test runs the
# armel binary under qemu-arm -cpu arm926 (label arm).
add_executable(drone_proxy_e2e_tests end_to_end_test.cpp)
target_link_libraries(drone_proxy_e2e_tests PRIVATE tandem_common tandem_test_support Catch2::Catch2WithMain util)
target_compile_definitions(drone_proxy_e2e_tests PRIVATE
  TANDEM_PROXY_BIN="$<TARGET_FILE:drone-proxy>" TANDEM_CLI_BIN="$<TARGET_FILE:tandem>")
add_dependencies(drone_proxy_e2e_tests drone-proxy tandem)
tandem_hosted(drone_proxy_e2e_tests)
tandem_catch_tests(drone_proxy_e2e_tests "host:drone-proxy:e2e:" REALTIME TIMEOUT 120)
if(TANDEM_CROSS)
  foreach(name "take-off move hover and land then serial silence hovers and lands"
               "the proxy re-handshakes when the emulator restarts"
               "emulator frozen or killed in flight: NavdataStale then land and no take-off by itself"
               "bad arguments and an unopenable device give clear errors")
    add_test(NAME "arm:drone-proxy:e2e:${name}" COMMAND drone_proxy_e2e_tests -w NoTests "${name}")
    set_tests_properties("arm:drone-proxy:e2e:${name}" PROPERTIES LABELS arm TIMEOUT 180
      ENVIRONMENT "TANDEM_PROXY_CMD=qemu-arm -cpu arm926 ${TANDEM_SUB_ARM}/drone-proxy")
  endforeach()
  # Every system call of the armel proxy in a live relay, against Linux 2.6.27.
  add_test(NAME "arm:drone-proxy:syscalls no newer than Linux 2.6.27"
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/syscall_census.py
      --e2e $<TARGET_FILE:drone_proxy_e2e_tests> --proxy ${TANDEM_SUB_ARM}/drone-proxy)
  set_tests_properties("arm:drone-proxy:syscalls no newer than Linux 2.6.27" PROPERTIES
    LABELS arm TIMEOUT 300)
endif()

# bench_proxy (make bench): relay latency, CPU and RSS of the native drone-proxy.
add_executable(bench_proxy bench_proxy.cpp)
target_link_libraries(bench_proxy PRIVATE tandem_proxy_core util)
target_compile_definitions(bench_proxy PRIVATE TANDEM_PROXY_BIN="$<TARGET_FILE:drone-proxy>"
  TANDEM_FIXTURE="${PROJECT_SOURCE_DIR}/tests/fixtures/ardrone2-navdata-full.bin")
add_dependencies(bench_proxy drone-proxy)
tandem_add_bench(bench_proxy)
