# The follower board's sub-build (static armhf, Cortex-A8 NEON): the follower runtime's
# tests, run by the host build under `qemu-arm -cpu cortex-a8` (label arm).
set(catch_dir ${CMAKE_BINARY_DIR}/catch2-include)
configure_file(/usr/include/catch2/catch.hpp ${catch_dir}/catch2/catch.hpp COPYONLY)
add_library(tandem_catch_main_armhf STATIC ${PROJECT_SOURCE_DIR}/tests/arm/catch_main.cpp)
target_include_directories(tandem_catch_main_armhf PUBLIC ${catch_dir})
tandem_hosted(tandem_catch_main_armhf)

set(rt ${PROJECT_SOURCE_DIR}/tests/follower-runtime)
add_executable(follower_runtime_tests_armhf ${rt}/v4l2_source_test.cpp ${rt}/iidc_source_test.cpp
                                            ${rt}/sources_test.cpp ${rt}/serial_link_test.cpp)
target_link_libraries(follower_runtime_tests_armhf PRIVATE tandem_follower_runtime
                      tandem_sim_frames tandem_catch_main_armhf util)
tandem_hosted(follower_runtime_tests_armhf)
tandem_arm_binary_check(follower_runtime_tests_armhf)
add_test(NAME arm:follower-runtime:tests COMMAND follower_runtime_tests_armhf)

# The IIDC bundle's tests (dynamic, beside the bundle: follower/runtime/bundle).
if(TANDEM_ARMHF_FOLLOWER)
  add_subdirectory(iidc)
endif()

# The detector's vector probe filter (GCC vector extensions: NEON here, SSE2 on the host).
add_executable(vision_probe_tests_armhf ${PROJECT_SOURCE_DIR}/tests/vision/probe_filter_test.cpp)
target_link_libraries(vision_probe_tests_armhf PRIVATE tandem_vision tandem_catch_main_armhf)
tandem_hosted(vision_probe_tests_armhf)
tandem_arm_binary_check(vision_probe_tests_armhf)
add_test(NAME arm:vision:probe-filter COMMAND vision_probe_tests_armhf)
