# Tests that run artefacts of the AVR and ARM sub-builds from the host build.
# Bit-exactness: each target's vector output must equal the native output.
set(compare ${CMAKE_CURRENT_SOURCE_DIR}/compare_output.cmake)
set(qemu qemu-arm -cpu arm926)

# avr:<area>:vectors (ATmega1284P) and avr:<area>:vectors-644p: <reference> natively against
# <area>_vectors_avr.elf (tests/avr) under simavr; extra arguments go to `tandem avr-run`.
function(tandem_avr_vector_tests area reference)
  foreach(sub sub-avr sub-avr644)
    set(elf ${CMAKE_BINARY_DIR}/${sub}/bin/${area}_vectors_avr.elf)
    set(name avr:${area}:vectors)
    if(sub STREQUAL "sub-avr644")
      set(name avr:${area}:vectors-644p)
    endif()
    list(JOIN ARGN "|" run_args)
    if(run_args)
      set(run_args "${run_args}|")
    endif()
    add_test(NAME ${name}
      COMMAND ${CMAKE_COMMAND} -DREFERENCE=$<TARGET_FILE:${reference}>
              "-DTARGET=$<TARGET_FILE:tandem>|avr-run|${run_args}${elf}"
              -P ${compare})
    set_tests_properties(${name} PROPERTIES LABELS avr)
  endforeach()
endfunction()
tandem_avr_vector_tests(common common_vectors)
tandem_avr_vector_tests(leader leader_vectors --max-seconds 600)

add_test(NAME arm:common:vectors
  COMMAND ${CMAKE_COMMAND} -DREFERENCE=$<TARGET_FILE:common_vectors>
          "-DTARGET=qemu-arm|-cpu|arm926|${TANDEM_SUB_ARM}/common_vectors_arm"
          -P ${compare})
set_tests_properties(arm:common:vectors PROPERTIES LABELS arm)

add_test(NAME arm:common:tests COMMAND ${qemu} ${TANDEM_SUB_ARM}/common_tests_arm)
set_tests_properties(arm:common:tests PROPERTIES LABELS arm)

# Sub-builds must be current before these run (ctest does not build): the host
# build depends on them, see the top-level CMakeLists.txt.

add_test(NAME arm:ardrone:tests COMMAND ${qemu} ${TANDEM_SUB_ARM}/ardrone_tests_arm)
set_tests_properties(arm:ardrone:tests PROPERTIES LABELS arm)

# The follower board's sub-build (static armhf Cortex-A8 NEON) under its own core.
set(qemu_a8 qemu-arm -cpu cortex-a8)
add_test(NAME arm:follower-runtime:tests COMMAND ${qemu_a8} ${TANDEM_SUB_ARMHF}/follower_runtime_tests_armhf)
set_tests_properties(arm:follower-runtime:tests PROPERTIES LABELS arm)
add_test(NAME arm:vision:probe-filter COMMAND ${qemu_a8} ${TANDEM_SUB_ARMHF}/vision_probe_tests_armhf)
set_tests_properties(arm:vision:probe-filter PROPERTIES LABELS arm)
