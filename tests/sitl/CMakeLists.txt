# tandem sitl: its pure parts (host:sitl:...), and real-time runs of the real programs
# (needs the cross-built leader ELF and armel drone-proxy: TANDEM_CROSS).
add_executable(sitl_tests sitl_parts_test.cpp)
target_link_libraries(sitl_tests PRIVATE tandem_sitl tandem_drone_sim Catch2::Catch2WithMain)
tandem_hosted(sitl_tests)
tandem_catch_tests(sitl_tests "host:sitl:")

# The real-time runs use tandem sitl's default binaries: in the host preset the sub-builds'
# leader ELF and armel drone-proxy; elsewhere build/avr and build/arm (run the binary).
add_executable(sitl_run_tests sitl_run_test.cpp)
target_link_libraries(sitl_run_tests PRIVATE Catch2::Catch2WithMain nlohmann_json::nlohmann_json)
target_compile_definitions(sitl_run_tests PRIVATE TANDEM_CLI_BIN="$<TARGET_FILE:tandem>")
add_dependencies(sitl_run_tests tandem follower drone-proxy)
tandem_hosted(sitl_run_tests)
if(TANDEM_CROSS)
  add_dependencies(sitl_run_tests sub-avr sub-arm)
  if(TANDEM_ARMHF_FOLLOWER)  # the sub-armhf build has the follower program
    add_dependencies(sitl_run_tests sub-armhf)
    target_compile_definitions(sitl_run_tests PRIVATE TANDEM_SITL_ARMHF=1)
  endif()
  # Real time and about a core each: one at a time.
  tandem_catch_tests(sitl_run_tests "host:sitl:run:" REALTIME TIMEOUT 240 RUN_SERIAL ON)
endif()
