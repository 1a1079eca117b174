# Toolchain for the ARM programs: one static armel ARMv5TE binary runs on the
# AR.Drone 1.0 (ARM926EJ-S, Linux 2.6.27) and the 2.0 (Cortex-A8, Linux 2.6.32).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-linux-gnueabi-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabi-g++)
set(CMAKE_C_FLAGS_INIT "-march=armv5te -Wno-psabi")
set(CMAKE_CXX_FLAGS_INIT "-march=armv5te -Wno-psabi")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static")

# Tests run under user-mode qemu with the AR.Drone 1.0's core.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm;-cpu;arm926)

set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
