# cmake -DBINARY=<file> -DMAX_BYTES=<n> -P check_binary_size.cmake
file(SIZE "${BINARY}" size)
if(size GREATER MAX_BYTES)
  message(FATAL_ERROR "${BINARY} is ${size} bytes, over the budget of ${MAX_BYTES} bytes")
endif()
message(STATUS "${BINARY}: ${size} bytes (budget ${MAX_BYTES})")
