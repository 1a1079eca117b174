# bench_firmware (make bench): worst-case control-step cycles and the stack high-water
# mark over a full circle mission, measured on the firmware's timing pins under simavr
# (host-tools/fil). Needs both AVR sub-builds' leader ELFs.
add_executable(bench_firmware bench_firmware.cpp)
target_link_libraries(bench_firmware PRIVATE tandem_leader_fil tandem_leader_core)
target_compile_definitions(bench_firmware PRIVATE
  TANDEM_LEADER_ELF="${TANDEM_SUB_AVR}/leader.elf"
  TANDEM_LEADER_ELF_644P="${TANDEM_SUB_AVR644}/leader.elf")
tandem_add_bench(bench_firmware)
add_dependencies(bench_firmware sub-avr sub-avr644)
