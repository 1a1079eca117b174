# The IIDC source on the board's dynamic build (follower/runtime/bundle): the seam tests
# and the real libdc1394 (Debian 12 armhf), run by the host build under
# qemu-arm -cpu cortex-a8 with the bundle's own loader and libraries.
string(REPLACE "-static" "" CMAKE_EXE_LINKER_FLAGS "${CMAKE_EXE_LINKER_FLAGS}")
set(rt ${PROJECT_SOURCE_DIR}/tests/follower-runtime)
add_executable(follower_iidc_tests_armhf ${rt}/iidc_source_test.cpp ${rt}/iidc_dc1394_test.cpp)
target_link_libraries(follower_iidc_tests_armhf PRIVATE tandem_follower_dc1394
                      tandem_follower_runtime tandem_catch_main_armhf)
target_link_options(follower_iidc_tests_armhf PRIVATE -static-libstdc++ -static-libgcc)
tandem_hosted(follower_iidc_tests_armhf)
tandem_arm_binary_check(follower_iidc_tests_armhf)
