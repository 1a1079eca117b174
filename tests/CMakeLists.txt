# Host test tree. Tests are labelled host, avr or arm; names carry the same prefix.
add_subdirectory(common)
add_subdirectory(camera)
add_subdirectory(geometry)
add_subdirectory(drone-model)
add_subdirectory(leader)
if(TANDEM_CROSS)
  add_subdirectory(cross)
  add_subdirectory(firmware)
endif()

# One style everywhere: every C/C++ source is clang-formatted with .clang-format.
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME host:style:clang-format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format --check)
set_tests_properties(host:style:clang-format PROPERTIES LABELS host)
