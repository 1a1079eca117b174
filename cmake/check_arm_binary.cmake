# cmake -DBINARY=<file> -P check_arm_binary.cmake
file(STRINGS "${BINARY}" hits REGEX "newer kernel is required")
if(hits)
  message(FATAL_ERROR "${BINARY} contains libgcc's kernel-helper check (\"${hits}\"): "
                      "it would abort on the AR.Drones' 2.6 kernels. Avoid 64-bit __sync/atomics.")
endif()
