# AVR sub-build: the common-layer and leader-core test vectors as simavr test ELFs
# (compared with the native output by tests/cross). Output over avr_test_io (polled UART0).
# The helpers are the host's tests/support header (tandem/test/vectors.hpp, freestanding).
function(tandem_avr_test_elf tgt)
  add_executable(${tgt} vectors_avr_main.cpp ${ARGN} avr_test_io.cpp)
  target_include_directories(${tgt} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/include)
  tandem_freestanding(${tgt})
  tandem_warnings(${tgt})
  tandem_avr_simavr_tag(${tgt})
  target_compile_options(${tgt} PRIVATE -ffunction-sections -fdata-sections)
  target_link_options(${tgt} PRIVATE -Wl,--gc-sections)
endfunction()

tandem_avr_test_elf(common_vectors_avr.elf ../vectors/common_vectors.cpp)
target_link_libraries(common_vectors_avr.elf PRIVATE tandem_common)

tandem_avr_test_elf(leader_vectors_avr.elf ../vectors/leader_vectors.cpp)
target_link_libraries(leader_vectors_avr.elf PRIVATE tandem_leader_core)
