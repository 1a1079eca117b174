# Host unit tests of the leader's pure core (firmware-leader/core, host build) and of
# flashing and parameters (host-tools/flash, host-tools/leader-tools: tandem flash, tandem
# param).
add_executable(leader_tests
  controller_test.cpp
  flash_test.cpp
  leader_app_test.cpp
  mission_test.cpp
  odometry_test.cpp
  param_tool_test.cpp
  params_test.cpp
  trajectory_test.cpp
)
target_link_libraries(leader_tests PRIVATE tandem_leader_core tandem_leader_tools tandem_flash tandem_test_support Catch2::Catch2WithMain util)
# The path only where it is read: the other objects compile the same in every checkout.
set_property(SOURCE param_tool_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tandem_hosted(leader_tests)
tandem_catch_tests(leader_tests "host:leader:")

# The verb itself: the dry run checks the image and prints the exact command; a missing
# port, and in the dry run too a missing or oversized image, fail before avrdude runs
# (exit 2, the reason on stderr).
add_test(NAME host:leader:flash-verb-dry-run
         COMMAND tandem flash --dry-run --programmer stk500v2 --port /dev/ttyACM0 --part m644p --baud 57600
                 --hex tiny.hex
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(host:leader:flash-verb-dry-run PROPERTIES LABELS host PASS_REGULAR_EXPRESSION
  "^avrdude -p m644p -c stk500v2 -P /dev/ttyACM0 -b 57600 -U flash:w:tiny\\.hex:i\n$")
add_test(NAME host:leader:flash-verb-refusals
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:tandem> -DDIR=${CMAKE_CURRENT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/flash_refusals.cmake)
set_tests_properties(host:leader:flash-verb-refusals PROPERTIES LABELS host)

# Leader-core test vectors, natively: the reference the simavr runs (tests/avr, compared in
# tests/cross as avr:leader:vectors*) must match byte for byte.
add_executable(leader_vectors ${PROJECT_SOURCE_DIR}/tests/vectors/vectors_main.cpp
                              ${PROJECT_SOURCE_DIR}/tests/vectors/leader_vectors.cpp)
target_link_libraries(leader_vectors PRIVATE tandem_leader_core tandem_test_support)
tandem_hosted(leader_vectors)
