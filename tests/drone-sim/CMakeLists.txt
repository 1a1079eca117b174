add_executable(drone_sim_tests drone_emulator_test.cpp drone_sim_cli_test.cpp)
target_link_libraries(drone_sim_tests PRIVATE tandem_drone_sim Catch2::Catch2WithMain)
# The path only where it is read: the other objects compile the same in every checkout.
set_property(SOURCE drone_sim_cli_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TANDEM_CLI_BIN="$<TARGET_FILE:tandem>")
add_dependencies(drone_sim_tests tandem)
tandem_hosted(drone_sim_tests)
tandem_catch_tests(drone_sim_tests "host:drone-sim:")
