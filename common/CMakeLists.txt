# The common fixed-point protocol layer: freestanding C++14 shared by the leader's AVR
# firmware, the ARM programs on the drones and the host tools. No heap, no exceptions,
# no RTTI, no standard library headers.
add_library(tandem_common STATIC src/frame.cpp)
target_include_directories(tandem_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
tandem_freestanding(tandem_common)
tandem_warnings(tandem_common)
target_compile_options(tandem_common PRIVATE -Wconversion -Wsign-conversion)
# On the AVR: one section per function and object, so firmware links (--gc-sections)
# keep only what they call, and the leader's size options.
tandem_avr_size_options(tandem_common)
