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

# Every public header must compile on its own (self-contained), on every target.
file(GLOB TANDEM_COMMON_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/tandem/*.hpp)
set(header_check_sources)
foreach(h ${TANDEM_COMMON_HEADERS})
  get_filename_component(name ${h} NAME_WE)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/header_check/${name}.cpp)
  file(CONFIGURE OUTPUT ${src} CONTENT "#include \"tandem/${name}.hpp\"\n#include \"tandem/${name}.hpp\"\n")
  list(APPEND header_check_sources ${src})
endforeach()
add_library(tandem_common_header_check OBJECT ${header_check_sources})
target_include_directories(tandem_common_header_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
tandem_freestanding(tandem_common_header_check)
tandem_warnings(tandem_common_header_check)
