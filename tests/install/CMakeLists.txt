# `cmake --install` into a temporary prefix: the installed tandem runs and finds its data
# files there, not in the source tree.
add_test(NAME host:install:prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
                 -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(host:install:prefix PROPERTIES LABELS host)
