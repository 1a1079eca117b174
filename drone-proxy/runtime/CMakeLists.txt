# The drone-proxy executable: native (tests, bench) and static armel (the drones).
add_executable(drone-proxy main.cpp)
target_link_libraries(drone-proxy PRIVATE tandem_proxy_core tandem_posix)
tandem_hosted(drone-proxy)
if(TANDEM_TARGET STREQUAL "arm")
  # One binary for both drones: -march=armv5te -static from the toolchain file; strip it
  # and hold it to the size budget.
  target_link_options(drone-proxy PRIVATE -s)
  tandem_arm_binary_check(drone-proxy)
  add_custom_command(TARGET drone-proxy POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:drone-proxy> -DMAX_BYTES=1572864
            -P ${PROJECT_SOURCE_DIR}/cmake/check_binary_size.cmake
    VERBATIM)
endif()
