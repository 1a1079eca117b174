# The follower program's runtime: camera sources through their seams (fake V4L2 device,
# fake libdc1394), replay, the simulation socket with its writer, the serial link; where
# libdc1394 is found, the real one too (iidc_dc1394_test.cpp).
add_executable(follower_runtime_tests v4l2_source_test.cpp iidc_source_test.cpp sources_test.cpp
                                      serial_link_test.cpp)
target_link_libraries(follower_runtime_tests PRIVATE tandem_follower_runtime tandem_sim_frames
                      Catch2::Catch2WithMain util)
if(TARGET tandem_follower_dc1394)
  target_sources(follower_runtime_tests PRIVATE iidc_dc1394_test.cpp)
  target_link_libraries(follower_runtime_tests PRIVATE tandem_follower_dc1394)
endif()
tandem_hosted(follower_runtime_tests)
tandem_catch_tests(follower_runtime_tests "host:follower-runtime:")

# The board's IIDC bundle (sub-armhf/follower-iidc, follower/runtime/bundle) under
# qemu-arm -cpu cortex-a8: the IIDC tests through the bundle's loader and libraries, the
# bundle's launcher without a camera (exit 2, "no IIDC camera"), and the static board
# build pointing at the bundle.
if(TANDEM_CROSS AND TANDEM_ARMHF_FOLLOWER)
  set(bundle ${CMAKE_BINARY_DIR}/sub-armhf/follower-iidc)
  set(expect ${PROJECT_SOURCE_DIR}/tests/arm-follower/expect_exit.cmake)
  set(args --serial|/dev/null|--config|${PROJECT_SOURCE_DIR}/follower/config/follower.yaml|--log|${CMAKE_CURRENT_BINARY_DIR}/iidc.csv)
  add_test(NAME arm:follower-iidc:tests COMMAND qemu-arm -cpu cortex-a8
           ${bundle}/lib/ld-linux-armhf.so.3 --library-path ${bundle}/lib
           ${TANDEM_SUB_ARMHF}/follower_iidc_tests_armhf)
  add_test(NAME "arm:follower-iidc:bundle without a camera exits 2"
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${bundle}/follower|--camera|iidc:|${args}" -DEXIT=2
                   "-DEXPECT=^follower: camera iidc:\\(first camera\\): no IIDC camera found[^\n]*\n$"
                   "-DENV=TANDEM_FOLLOWER_EMULATOR=qemu-arm -cpu cortex-a8" -P ${expect})
  add_test(NAME "arm:follower-iidc:bundle help"
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${bundle}/follower|--help" -DEXIT=0
                   "-DEXPECT=iidc:\\[GUID\\]" "-DENV=TANDEM_FOLLOWER_EMULATOR=qemu-arm -cpu cortex-a8"
                   -P ${expect})
  add_test(NAME "arm:follower-iidc:static build names the bundle"
           COMMAND ${CMAKE_COMMAND}
                   "-DCOMMAND=qemu-arm|-cpu|cortex-a8|${TANDEM_SUB_ARMHF}/follower|--camera|iidc:|${args}"
                   -DEXIT=2 "-DEXPECT=built without libdc1394 .*install the IIDC bundle" -P ${expect})
  set_tests_properties(arm:follower-iidc:tests "arm:follower-iidc:bundle without a camera exits 2"
                       "arm:follower-iidc:bundle help" "arm:follower-iidc:static build names the bundle"
                       PROPERTIES LABELS arm TIMEOUT 120)
endif()
