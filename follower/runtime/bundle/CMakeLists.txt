# The follower for IIDC cameras on the board (docs/follower.md, IIDC on the board): the
# same main.cpp, dynamically linked against Debian 12 armhf libdc1394 (Debian has no
# static libudev, which its libusb-1.0 needs), shipped as a bundle with its own loader
# and libraries: <build>/follower-iidc/{follower,bin/follower,lib/}. The static follower
# stays the build for V4L2, replay and simulation cameras.
include(${PROJECT_SOURCE_DIR}/cmake/FollowerBundle.cmake)
# This directory's programs link dynamically (the toolchain's -static is for the others).
string(REPLACE "-static" "" CMAKE_EXE_LINKER_FLAGS "${CMAKE_EXE_LINKER_FLAGS}")

add_executable(follower_iidc ../main.cpp)
target_link_libraries(follower_iidc PRIVATE tandem_follower_dc1394 tandem_follower_runtime
                      tandem_follower_pipeline)
# libstdc++ and libgcc linked in: the bundle ships only C libraries.
target_link_options(follower_iidc PRIVATE -s -static-libstdc++ -static-libgcc)
tandem_hosted(follower_iidc)
tandem_arm_binary_check(follower_iidc)
tandem_follower_bundle(follower_iidc_bundle follower_iidc ${CMAKE_BINARY_DIR}/follower-iidc ALL
                       LIB_DIRS ${TANDEM_ARMHF_BUNDLE_LIB_DIRS})
