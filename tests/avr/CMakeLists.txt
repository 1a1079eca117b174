# AVR sub-build: the common-layer and leader-core test vectors as simavr test ELFs
# (compared with the native output by tests/cross). Output over avr_test_io (polled UART0).
function(tandem_avr_test_elf tgt)
  add_executable(${tgt} ${ARGN} avr_test_io.cpp)
  tandem_freestanding(${tgt})
  tandem_warnings(${tgt})
  tandem_avr_simavr_tag(${tgt})
  target_compile_options(${tgt} PRIVATE -ffunction-sections -fdata-sections)
  target_link_options(${tgt} PRIVATE -Wl,--gc-sections)
endfunction()

tandem_avr_test_elf(common_vectors_avr.elf vectors_avr_main.cpp ../vectors/common_vectors.cpp)
target_link_libraries(common_vectors_avr.elf PRIVATE tandem_common)

tandem_avr_test_elf(leader_vectors_avr.elf leader_vectors_avr_main.cpp ../vectors/leader_vectors.cpp)
target_link_libraries(leader_vectors_avr.elf PRIVATE tandem_leader_core)
