# The closed-loop simulation: scenario loader, region rendering vs the detector, short
# closed-loop runs of every scenario, determinism, `tandem sim` exit codes.
add_executable(sim_tests scenario_test.cpp region_detector_test.cpp closed_loop_test.cpp
                         leader_tracking_test.cpp)
target_link_libraries(sim_tests PRIVATE tandem_sim Catch2::Catch2WithMain)
# The path only where it is read: the other objects compile the same in every checkout.
set_property(SOURCE scenario_test.cpp closed_loop_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TANDEM_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/host-tools/sim/scenarios")
set_property(SOURCE closed_loop_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TANDEM_CROSS)
  # The firmware-leader scenarios need the leader ELF of the AVR sub-build.
  set_property(SOURCE closed_loop_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    TANDEM_LEADER_ELF="${TANDEM_SUB_AVR}/leader.elf" TANDEM_HAVE_LEADER_ELF=1)
  add_dependencies(sim_tests sub-avr)
else()
  set_property(SOURCE closed_loop_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    TANDEM_LEADER_ELF="" TANDEM_HAVE_LEADER_ELF=0)
endif()
tandem_hosted(sim_tests)
tandem_catch_tests(sim_tests "host:sim:")

add_executable(sim_cli_tests cli_test.cpp)
target_link_libraries(sim_cli_tests PRIVATE nlohmann_json::nlohmann_json Catch2::Catch2WithMain)
target_compile_definitions(sim_cli_tests PRIVATE TANDEM_BIN="$<TARGET_FILE:tandem>")
add_dependencies(sim_cli_tests tandem)
tandem_hosted(sim_cli_tests)
tandem_catch_tests(sim_cli_tests "host:sim-cli:")

if(TANDEM_CROSS)
  # bench_sim (make bench): real-time factor of the whole loop and its breakdown (needs
  # the leader ELF).
  add_executable(bench_sim bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE tandem_sim)
  target_compile_definitions(bench_sim PRIVATE
    TANDEM_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/host-tools/sim/scenarios"
    TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TANDEM_LEADER_ELF="${TANDEM_SUB_AVR}/leader.elf")
  tandem_add_bench(bench_sim)
  add_dependencies(bench_sim sub-avr)
endif()
