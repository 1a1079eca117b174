# Firmware in the loop (host): the real leader ELF under simavr against the AR.Drone
# model. A library for the avr:firmware:* tests (tests/firmware) and bench_firmware.
add_library(tandem_leader_fil STATIC src/command_mapping.cpp src/rig.cpp src/tracking.cpp)
target_include_directories(tandem_leader_fil PUBLIC include)
target_link_libraries(tandem_leader_fil PUBLIC tandem_avrsim tandem_drone_model tandem_ardrone tandem_common)
tandem_hosted(tandem_leader_fil)

if(TANDEM_CROSS)
  # Worst-case control-step cycles and the stack high-water mark over a full circle
  # mission, measured on the firmware's timing pins under simavr.
  add_executable(bench_firmware bench_firmware.cpp)
  target_link_libraries(bench_firmware PRIVATE tandem_leader_fil tandem_leader_core)
  target_compile_definitions(bench_firmware PRIVATE
    TANDEM_LEADER_ELF="${TANDEM_SUB_AVR}/leader.elf"
    TANDEM_LEADER_ELF_644P="${TANDEM_SUB_AVR644}/leader.elf")
  tandem_hosted(bench_firmware)
  tandem_add_bench(bench_firmware)
  add_dependencies(bench_firmware sub-avr sub-avr644)
endif()
