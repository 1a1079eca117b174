# The leader firmware image: the core plus the thin AVR runtime (UART, tick, EEPROM,
# watchdog). Budget: 32 KiB flash (half the ATmega644P), 2 KiB static RAM (avr-size -C is
# printed; the build fails past them). The .mmcu tag lets simavr run the ELF unmodified; the .hex has none.
add_executable(leader main.cpp eeprom_storage.cpp reset_cause.cpp tick.cpp uart.cpp)
set_target_properties(leader PROPERTIES SUFFIX ".elf")  # bin/leader.elf and bin/leader.hex
target_link_libraries(leader PRIVATE tandem_leader_core)
tandem_freestanding(leader)
tandem_warnings(leader)
tandem_avr_simavr_tag(leader)
tandem_avr_size_options(leader)
target_link_options(leader PRIVATE -mrelax)
target_link_options(leader PRIVATE -Wl,--gc-sections)
tandem_avr_image(leader 32768 2048)
