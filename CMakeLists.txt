# Tandem: one quadrotor follows another using onboard vision.
# One source tree, three kinds of target:
#   host (default) - simulation, tools, tests; also drives the two cross builds below
#   avr            - the leader's firmware (cmake/avr-gcc.cmake)
#   arm            - the programs that run on the AR.Drones (cmake/arm-linux-gnueabi.cmake)
#                    and on the follower's board (cmake/armhf-cortex-a8.cmake)
cmake_minimum_required(VERSION 3.25)
project(tandem VERSION 0.1.0 LANGUAGES C CXX)

include(cmake/TandemTarget.cmake)
include(cmake/TandemHeaderCheck.cmake)
# Every public header of every library compiles on its own, on this target (runs at the
# end of this file, whichever branch below returns).
cmake_language(DEFER CALL tandem_check_all_headers)

add_subdirectory(common)

if(TANDEM_TARGET STREQUAL "avr")
  add_subdirectory(firmware-leader)
  add_subdirectory(tests/avr)
  return()
endif()

if(TANDEM_TARGET STREQUAL "arm" AND TANDEM_ARM_BOARD STREQUAL "follower")
  # The follower board (cmake/armhf-cortex-a8.cmake): the follower program and its tests.
  enable_testing()
  include(cmake/ArmhfDeps.cmake)
  add_subdirectory(posix)
  add_subdirectory(follower)
  add_subdirectory(host-tools/sim-frames)
  add_subdirectory(tests/arm-follower)
  return()
endif()

if(TANDEM_TARGET STREQUAL "arm")
  enable_testing()
  add_subdirectory(posix)
  add_subdirectory(drone-proxy)
  add_subdirectory(tests/arm)
  return()
endif()

# ---- host ---------------------------------------------------------------------------------------
option(TANDEM_CROSS "Also build the AVR and ARM sub-builds and run their tests from this build" ON)
option(TANDEM_SANITIZE "Build the common-layer sanitizer tests (ASan+UBSan)" ON)

find_package(PkgConfig REQUIRED)
find_package(Catch2 2.13 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(SIMAVR REQUIRED IMPORTED_TARGET simavr)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)
include(Catch)
enable_testing()
add_custom_target(bench)  # see tandem_add_bench()

if(TANDEM_CROSS)
  include(ExternalProject)
  # Each sub-build is a full configure of this same tree with its own toolchain.
  function(tandem_sub_build name toolchain)
    ExternalProject_Add(${name}
      SOURCE_DIR ${PROJECT_SOURCE_DIR}
      BINARY_DIR ${CMAKE_BINARY_DIR}/${name}
      CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/${toolchain} ${ARGN}
      CMAKE_GENERATOR ${CMAKE_GENERATOR}
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON
      USES_TERMINAL_BUILD ON)
  endfunction()
  tandem_sub_build(sub-avr avr-gcc.cmake -DCMAKE_BUILD_TYPE=MinSizeRel -DAVR_MCU=atmega1284p)
  tandem_sub_build(sub-avr644 avr-gcc.cmake -DCMAKE_BUILD_TYPE=MinSizeRel -DAVR_MCU=atmega644p)
  tandem_sub_build(sub-arm arm-linux-gnueabi.cmake -DCMAKE_BUILD_TYPE=Release)
  option(TANDEM_ARMHF_FOLLOWER "Also build and test the follower program for armhf" ON)
  tandem_sub_build(sub-armhf armhf-cortex-a8.cmake -DCMAKE_BUILD_TYPE=Release
                   -DTANDEM_ARMHF_FOLLOWER=${TANDEM_ARMHF_FOLLOWER})
  set(TANDEM_SUB_AVR ${CMAKE_BINARY_DIR}/sub-avr/bin)
  set(TANDEM_SUB_AVR644 ${CMAKE_BINARY_DIR}/sub-avr644/bin)
  set(TANDEM_SUB_ARM ${CMAKE_BINARY_DIR}/sub-arm/bin)
  set(TANDEM_SUB_ARMHF ${CMAKE_BINARY_DIR}/sub-armhf/bin)
endif()

# Test code that needs a cross-built artefact checks TANDEM_CROSS and uses TANDEM_SUB_*.
add_subdirectory(firmware-leader)
add_subdirectory(posix)
add_subdirectory(drone-proxy)
add_subdirectory(follower)
add_subdirectory(host-tools)
add_subdirectory(tests)

# The asan preset (TANDEM_SANITIZED): g++ 12's -Wmaybe-uninitialized fires falsely inside
# libstdc++'s std::regex automaton under -fsanitize at -O1 (GCC's manual: sanitizers raise
# that warning's false-positive rate; it advises against -Werror with them). Kept as a
# warning only where it fires; the host presets keep it an error everywhere.
if(TANDEM_SANITIZED)
  target_compile_options(tandem_sitl PRIVATE -Wno-error=maybe-uninitialized)
endif()

