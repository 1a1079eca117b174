# Host test tree. Tests are labelled host, avr or arm; names carry the same prefix.

# Registers every Catch2 case of `tgt` as a ctest test named <prefix><case>, labelled by
# the prefix (host:, avr: or arm:); further arguments are test properties (e.g. TIMEOUT
# 120), except DISCOVERY_MODE <mode> and REALTIME. -w NoTests makes a case whose name ctest
# cannot pass back to Catch (e.g. one with ';') fail instead of silently running nothing.
# REALTIME adds the label `realtime`: real processes on the wall clock with timing bounds;
# in sanitized builds they also run alone (RUN_SERIAL; docs/reliability.md).
function(tandem_catch_tests tgt prefix)
  string(REGEX MATCH "^(host|avr|arm):" label "${prefix}")
  if(NOT label)
    message(FATAL_ERROR "tandem_catch_tests: prefix '${prefix}' must start with host:, avr: or arm:")
  endif()
  string(REPLACE ":" "" label "${label}")
  cmake_parse_arguments(arg "REALTIME" "DISCOVERY_MODE" "" ${ARGN})
  set(mode)
  if(arg_DISCOVERY_MODE)
    set(mode DISCOVERY_MODE ${arg_DISCOVERY_MODE})
  endif()
  catch_discover_tests(${tgt} EXTRA_ARGS -w NoTests TEST_PREFIX "${prefix}" ${mode}
                       PROPERTIES LABELS ${label} ${arg_UNPARSED_ARGUMENTS})
  if(arg_REALTIME)
    # The discovered names exist only when ctest runs (${tgt}_TESTS), and a second label
    # does not survive catch_discover_tests' PROPERTIES: set both in an include run after.
    set(serial)
    if(TANDEM_SANITIZED)
      set(serial " RUN_SERIAL ON")  # sanitized programs need more CPU: nothing beside them
    endif()
    set(f "${CMAKE_CURRENT_BINARY_DIR}/${tgt}_realtime.cmake")
    file(WRITE "${f}" "if(${tgt}_TESTS)\n  set_tests_properties(\${${tgt}_TESTS} PROPERTIES "
                      "LABELS \"${label};realtime\"${serial})\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${f}")
  endif()
endfunction()
add_subdirectory(support)
add_subdirectory(common)
add_subdirectory(camera)
add_subdirectory(geometry)
add_subdirectory(drone-model)
add_subdirectory(pose)
add_subdirectory(pose-accuracy)
add_subdirectory(follower)
add_subdirectory(tandem-cli)
add_subdirectory(ardrone)
add_subdirectory(drone-proxy)
add_subdirectory(drone-sim)
add_subdirectory(navdump)
add_subdirectory(posix)
add_subdirectory(serial-tools)
add_subdirectory(deploy)
add_subdirectory(leader)
add_subdirectory(imageio)
add_subdirectory(render)
add_subdirectory(vision)
add_subdirectory(fuzz)
add_subdirectory(follower-runtime)
add_subdirectory(follower-deploy)
add_subdirectory(follower-e2e)
add_subdirectory(sim)
add_subdirectory(install)
add_subdirectory(sitl)
if(TANDEM_CROSS)
  add_subdirectory(cross)
  add_subdirectory(firmware)
  add_subdirectory(fil)
endif()

# One style everywhere: every C/C++ source is clang-formatted with .clang-format.
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME host:style:clang-format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format --check)
set_tests_properties(host:style:clang-format PROPERTIES LABELS host)

# One direction of dependencies between the top-level folders (docs/architecture.md):
# includes, CMake paths and linked targets.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME host:style:layers COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-layers)
set_tests_properties(host:style:layers PROPERTIES LABELS host)

# Every path README.md and docs/ name exists (after `make test`: the build tree's too), and
# the docs point at nothing outside the repository.
set(doc_paths_args --build ${CMAKE_BINARY_DIR})
if(TANDEM_CROSS)
  list(APPEND doc_paths_args --cross)
endif()
add_test(NAME host:style:doc-paths
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-doc-paths ${doc_paths_args})
set_tests_properties(host:style:doc-paths PROPERTIES LABELS host)
