# `cmake --install` into a temporary prefix: the installed tandem runs and finds its data
# files there, not in the source tree, and flies the installed leader ELF when the build
# has one (the AVR sub-build's; build/avr's without the sub-builds).
if(TANDEM_CROSS)
  set(leader_elf ${TANDEM_SUB_AVR}/leader.elf)
else()
  set(leader_elf ${PROJECT_SOURCE_DIR}/build/avr/bin/leader.elf)
endif()
add_test(NAME host:install:prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
                 -DVERSION=${PROJECT_VERSION} -DLEADER_ELF=${leader_elf}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(host:install:prefix PROPERTIES LABELS host)
