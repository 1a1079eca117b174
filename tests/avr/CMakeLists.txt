# AVR sub-build: the common-layer test vectors as a simavr test ELF.
add_executable(common_vectors_avr.elf vectors_avr_main.cpp avr_test_io.cpp ../vectors/common_vectors.cpp)
target_link_libraries(common_vectors_avr.elf PRIVATE tandem_common)
tandem_freestanding(common_vectors_avr.elf)
tandem_warnings(common_vectors_avr.elf)
tandem_avr_simavr_tag(common_vectors_avr.elf)
target_link_options(common_vectors_avr.elf PRIVATE -Wl,--gc-sections)
target_compile_options(common_vectors_avr.elf PRIVATE -ffunction-sections -fdata-sections)
