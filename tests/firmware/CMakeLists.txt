# Firmware in the loop: the real leader ELF (the AVR sub-builds) under simavr against
# the AR.Drone model. Label avr, names avr:firmware:*.
add_executable(firmware_fil_tests firmware_fil_test.cpp)
target_link_libraries(firmware_fil_tests PRIVATE tandem_leader_fil tandem_leader_core
                                                 tandem_test_support Catch2::Catch2WithMain)
target_compile_definitions(firmware_fil_tests PRIVATE
  TANDEM_LEADER_ELF="${TANDEM_SUB_AVR}/leader.elf"
  TANDEM_LEADER_ELF_644P="${TANDEM_SUB_AVR644}/leader.elf")
tandem_hosted(firmware_fil_tests)
add_dependencies(firmware_fil_tests sub-avr sub-avr644)
tandem_catch_tests(firmware_fil_tests "avr:firmware:" DISCOVERY_MODE PRE_TEST)
