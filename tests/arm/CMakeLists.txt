# ARM sub-build: the portable common-layer tests and the test vectors, run by the host
# build under `qemu-arm -cpu arm926` (the AR.Drone 1.0's core).
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/common ${CMAKE_BINARY_DIR}/tests/common-portable)

# Catch2 is header-only; copy the header so that /usr/include (host glibc headers)
# never lands on the ARM include path.
set(catch_dir ${CMAKE_BINARY_DIR}/catch2-include)
configure_file(/usr/include/catch2/catch.hpp ${catch_dir}/catch2/catch.hpp COPYONLY)
add_library(tandem_catch_main_arm STATIC catch_main.cpp)
target_include_directories(tandem_catch_main_arm PUBLIC ${catch_dir})
tandem_hosted(tandem_catch_main_arm)

add_executable(common_tests_arm ${TANDEM_COMMON_PORTABLE_TESTS})
target_link_libraries(common_tests_arm PRIVATE tandem_common tandem_catch_main_arm)
tandem_hosted(common_tests_arm)
tandem_arm_binary_check(common_tests_arm)
add_test(NAME arm:common:tests COMMAND common_tests_arm)

add_executable(common_vectors_arm ${PROJECT_SOURCE_DIR}/tests/vectors/vectors_main.cpp
                                  ${PROJECT_SOURCE_DIR}/tests/vectors/common_vectors.cpp)
target_link_libraries(common_vectors_arm PRIVATE tandem_common)
target_include_directories(common_vectors_arm PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/include)
tandem_hosted(common_vectors_arm)
tandem_arm_binary_check(common_vectors_arm)
add_test(NAME arm:common:vectors COMMAND common_vectors_arm)

# The AR.Drone protocol library (navdata parser on the real capture, AT codec) on ARM.
add_executable(ardrone_tests_arm ${PROJECT_SOURCE_DIR}/tests/ardrone/navdata_parser_test.cpp
                                 ${PROJECT_SOURCE_DIR}/tests/ardrone/at_commands_test.cpp)
target_link_libraries(ardrone_tests_arm PRIVATE tandem_ardrone tandem_catch_main_arm)
target_compile_definitions(ardrone_tests_arm PRIVATE TANDEM_FIXTURE_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures")
tandem_hosted(ardrone_tests_arm)
tandem_arm_binary_check(ardrone_tests_arm)
add_test(NAME arm:ardrone:tests COMMAND ardrone_tests_arm)
