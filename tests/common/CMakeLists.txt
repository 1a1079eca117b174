# Common-layer tests. The portable ones also run on ARM under qemu (tests/arm).
set(TANDEM_COMMON_PORTABLE_TESTS
  ${CMAKE_CURRENT_SOURCE_DIR}/fixed_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frame_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/messages_test.cpp
  PARENT_SCOPE)
if(NOT TANDEM_TARGET STREQUAL "host")
  return()
endif()

add_executable(common_tests fixed_test.cpp frame_test.cpp messages_test.cpp budget_test.cpp
                            protocol_doc_test.cpp)
target_link_libraries(common_tests PRIVATE tandem_common tandem_protocol_tools Catch2::Catch2WithMain)
# The path only where it is read: the other objects compile the same in every checkout.
set_property(SOURCE protocol_doc_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tandem_hosted(common_tests)
tandem_catch_tests(common_tests "host:common:")

# The same decoder and codec tests with AddressSanitizer and UBSan: out-of-bounds
# reads or overflow UB anywhere in common/ fail the run.
if(TANDEM_SANITIZE)
  add_executable(common_tests_sanitized fixed_test.cpp frame_test.cpp messages_test.cpp
                                        ${PROJECT_SOURCE_DIR}/common/src/frame.cpp)
  target_include_directories(common_tests_sanitized PRIVATE ${PROJECT_SOURCE_DIR}/common/include)
  target_link_libraries(common_tests_sanitized PRIVATE Catch2::Catch2WithMain)
  target_compile_options(common_tests_sanitized PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all)
  target_link_options(common_tests_sanitized PRIVATE -fsanitize=address,undefined)
  tandem_hosted(common_tests_sanitized)
  add_test(NAME host:common:sanitized COMMAND common_tests_sanitized)
  set_tests_properties(host:common:sanitized PROPERTIES LABELS host)
endif()

# Test vectors, natively: the reference the AVR and ARM runs must match byte for byte.
add_executable(common_vectors ${PROJECT_SOURCE_DIR}/tests/vectors/vectors_main.cpp
                              ${PROJECT_SOURCE_DIR}/tests/vectors/common_vectors.cpp)
target_link_libraries(common_vectors PRIVATE tandem_common tandem_test_support)
tandem_hosted(common_vectors)
add_test(NAME host:common:vectors COMMAND common_vectors)
set_tests_properties(host:common:vectors PROPERTIES LABELS host)
