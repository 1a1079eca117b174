# Host test tree. Tests are labelled host, avr or arm; names carry the same prefix.
add_subdirectory(common)
add_subdirectory(camera)
add_subdirectory(geometry)
add_subdirectory(imageio)
add_subdirectory(render)
add_subdirectory(vision)
if(TANDEM_CROSS)
  add_subdirectory(cross)
endif()

# One style everywhere: every C/C++ source is clang-formatted with .clang-format.
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME host:style:clang-format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format --check)
set_tests_properties(host:style:clang-format PROPERTIES LABELS host)
