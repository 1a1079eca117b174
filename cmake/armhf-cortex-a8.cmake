# Toolchain for the follower's ARM board (a 700 MHz Cortex-A8 with NEON, Linux): static
# armhf binaries from Debian's g++-arm-linux-gnueabihf, tested under
# qemu-arm -cpu cortex-a8. The drones keep their armel build (arm-linux-gnueabi.cmake).
# Static yaml-cpp/libpng/zlib come from scripts/armhf-sysroot (TANDEM_ARMHF_SYSROOT).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR armv7-a)
set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
set(tandem_a8 "-mcpu=cortex-a8 -mfpu=neon -mfloat-abi=hard -Wno-psabi")
set(CMAKE_C_FLAGS_INIT "${tandem_a8}")
set(CMAKE_CXX_FLAGS_INIT "${tandem_a8}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static")
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm;-cpu;cortex-a8)
# Which ARM programs this configure builds: the follower board's (see CMakeLists.txt).
set(TANDEM_ARM_BOARD follower)

set(TANDEM_ARMHF_SYSROOT /var/cache/tandem/armhf-sysroot CACHE PATH
    "Unpacked armhf -dev packages (scripts/armhf-sysroot)")
set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabihf ${TANDEM_ARMHF_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
