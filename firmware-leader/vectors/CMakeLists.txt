# Leader-core test vectors: the same program natively and under simavr; the outputs must
# be byte-identical (avr:leader:vectors*, defined in the host build below).
if(TANDEM_TARGET STREQUAL "avr")
  add_executable(leader_vectors_avr.elf leader_vectors.cpp vectors_main.cpp
                                        ${PROJECT_SOURCE_DIR}/tests/avr/avr_test_io.cpp)
  target_link_libraries(leader_vectors_avr.elf PRIVATE tandem_leader_core)
  tandem_freestanding(leader_vectors_avr.elf)
  tandem_warnings(leader_vectors_avr.elf)
  tandem_avr_simavr_tag(leader_vectors_avr.elf)
  target_compile_options(leader_vectors_avr.elf PRIVATE -ffunction-sections -fdata-sections)
  target_link_options(leader_vectors_avr.elf PRIVATE -Wl,--gc-sections)
elseif(TANDEM_TARGET STREQUAL "host")
  add_executable(leader_vectors leader_vectors.cpp vectors_main.cpp)
  target_link_libraries(leader_vectors PRIVATE tandem_leader_core)
  tandem_hosted(leader_vectors)
  if(TANDEM_CROSS)
    foreach(sub sub-avr sub-avr644)
      set(name avr:leader:vectors)
      if(sub STREQUAL "sub-avr644")
        set(name avr:leader:vectors-644p)
      endif()
      add_test(NAME ${name}
        COMMAND ${CMAKE_COMMAND} -DREFERENCE=$<TARGET_FILE:leader_vectors>
                "-DTARGET=$<TARGET_FILE:tandem>|avr-run|--max-seconds|600|${CMAKE_BINARY_DIR}/${sub}/bin/leader_vectors_avr.elf"
                -P ${PROJECT_SOURCE_DIR}/tests/cross/compare_output.cmake)
      set_tests_properties(${name} PROPERTIES LABELS avr)
    endforeach()
  endif()
endif()
