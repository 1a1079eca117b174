# The leader firmware image: the core plus the thin AVR runtime (UART, tick, EEPROM,
# watchdog). Budget: 16 KiB flash, 2 KiB static RAM (avr-size -C is printed; the build
# fails past them). The .mmcu tag lets simavr run the ELF unmodified; the .hex has none.
add_executable(leader.elf main.cpp eeprom_storage.cpp reset_cause.cpp tick.cpp uart.cpp)
target_link_libraries(leader.elf PRIVATE tandem_leader_core)
tandem_freestanding(leader.elf)
tandem_warnings(leader.elf)
tandem_avr_simavr_tag(leader.elf)
target_compile_options(leader.elf PRIVATE -ffunction-sections -fdata-sections -mcall-prologues -mrelax)
target_link_options(leader.elf PRIVATE -mrelax)
target_link_options(leader.elf PRIVATE -Wl,--gc-sections)
tandem_avr_image(leader.elf 16384 2048)
