# The follower program's thin runtime: camera sources (V4L2, IIDC, replay, simulation
# socket), the serial link to the drone-proxy, latency statistics; and the program
# itself (main.cpp, once the pure core is there). Host and static armhf builds.
add_library(tandem_follower_runtime STATIC
  src/v4l2_io.cpp
  src/v4l2_source.cpp
  src/iidc_source.cpp
  src/iidc_unavailable.cpp
  src/frame_files.cpp
  src/replay_source.cpp
  src/sim_frame_wire.cpp
  src/sim_source.cpp
  src/camera_uri.cpp
  src/serial_link.cpp
  src/follower_args.cpp
  src/csv_log.cpp
)
target_include_directories(tandem_follower_runtime PUBLIC include)
target_link_libraries(tandem_follower_runtime PUBLIC tandem_vision tandem_posix tandem_common)
tandem_hosted(tandem_follower_runtime)

# PNG replay where libpng is there (host; armhf from scripts/armhf-sysroot).
if(TARGET PNG::PNG)
  target_link_libraries(tandem_follower_runtime PRIVATE PNG::PNG)
  target_compile_definitions(tandem_follower_runtime PRIVATE TANDEM_FOLLOWER_HAVE_PNG)
endif()
# IIDC cameras through libdc1394: the runtime library's make_dc1394_api() says "no
# libdc1394" (iidc_unavailable.cpp); a program that links the object library
# tandem_follower_dc1394 gets the real one instead (its object file defines the symbol
# before the archive is searched, so the archive's member is never pulled in). The host
# links it where libdc1394 is found; on armhf only the dynamic IIDC bundle does, since
# Debian has no static libudev for libusb-1.0 (bundle/CMakeLists.txt).
if(TANDEM_TARGET STREQUAL "host")
  pkg_check_modules(DC1394 IMPORTED_TARGET libdc1394-2)
  if(DC1394_FOUND)
    add_library(Dc1394::Dc1394 ALIAS PkgConfig::DC1394)
  endif()
endif()
if(TARGET Dc1394::Dc1394)
  add_library(tandem_follower_dc1394 OBJECT src/iidc_dc1394.cpp)
  target_link_libraries(tandem_follower_dc1394 PUBLIC tandem_follower_runtime Dc1394::Dc1394)
  tandem_hosted(tandem_follower_dc1394)
endif()

# The follower program (docs/follower.md): host build for tests and the simulation,
# static armhf for the board (stripped there).
# On armhf the program (and with it the pipeline) is built when TANDEM_ARMHF_FOLLOWER is on.
option(TANDEM_ARMHF_FOLLOWER "Build the follower program in the armhf sub-build" OFF)
if(TANDEM_TARGET STREQUAL "arm" AND NOT TANDEM_ARMHF_FOLLOWER)
  return()
endif()
add_executable(follower main.cpp)
target_link_libraries(follower PRIVATE tandem_follower_runtime tandem_follower_pipeline)
tandem_hosted(follower)
if(TANDEM_TARGET STREQUAL "arm")
  target_link_options(follower PRIVATE -s)
  tandem_arm_binary_check(follower)
  add_subdirectory(bundle)  # the IIDC follower: dynamic, with its libraries
elseif(TARGET tandem_follower_dc1394)
  target_link_libraries(follower PRIVATE tandem_follower_dc1394)
endif()
