# Host test tree. Tests are labelled host, avr or arm; names carry the same prefix.

# Registers every Catch2 case of `tgt` as a ctest test named <prefix><case>, label host
# (extra test PROPERTIES may follow). -w NoTests makes a case whose name ctest cannot
# pass back to Catch (e.g. one with ';') fail instead of silently running nothing.
function(tandem_catch_tests tgt prefix)
  set(props LABELS host)
  if(ARGN)
    list(APPEND props ${ARGN})
  endif()
  catch_discover_tests(${tgt} EXTRA_ARGS -w NoTests TEST_PREFIX "${prefix}" PROPERTIES ${props})
endfunction()
add_subdirectory(common)
add_subdirectory(camera)
add_subdirectory(geometry)
add_subdirectory(drone-model)
add_subdirectory(pose)
add_subdirectory(ardrone)
add_subdirectory(drone-proxy)
add_subdirectory(drone-sim)
add_subdirectory(navdump)
add_subdirectory(serial-tools)
add_subdirectory(deploy)
add_subdirectory(leader)
if(TANDEM_CROSS)
  add_subdirectory(cross)
  add_subdirectory(firmware)
endif()

# One style everywhere: every C/C++ source is clang-formatted with .clang-format.
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME host:style:clang-format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format --check)
set_tests_properties(host:style:clang-format PROPERTIES LABELS host)
