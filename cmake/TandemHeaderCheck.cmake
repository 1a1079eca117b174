# Every public header compiles on its own (self-contained) and twice in a row (guarded).
#
# tandem_check_headers(<dir>) compiles each <dir>/include/**.hpp alone in a generated
# translation unit, against every library defined in <dir> (their include paths and
# dependencies), with their language settings: freestanding C++14 if one of them is
# (common/, the leader core: checked on every target, since 16-bit int and avr-libc are
# what break them), else hosted C++20 (checked in the host build only: the ARM builds use
# the same compiler family and language). The object library <first lib>_header_check is
# part of `all`, so a header that is not self-contained breaks the build.
#
# tandem_check_all_headers() runs it for every folder of the tree that has an include/
# folder and defines a library: called once, deferred to the end of the top-level
# CMakeLists.txt, so a new library is checked without a line of its own.

function(tandem_check_headers dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  set(libs)
  set(freestanding OFF)
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(type MATCHES "^(STATIC|SHARED|OBJECT|INTERFACE)_LIBRARY$" AND NOT t MATCHES "_header_check$")
      list(APPEND libs ${t})
      get_target_property(std ${t} CXX_STANDARD)
      if(std STREQUAL "14")
        set(freestanding ON)
      endif()
    endif()
  endforeach()
  if(NOT libs OR (NOT freestanding AND NOT TANDEM_TARGET STREQUAL "host"))
    return()
  endif()
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS RELATIVE ${dir}/include ${dir}/include/*.hpp)
  list(SORT headers)
  list(GET libs 0 first)
  set(sources)
  foreach(h ${headers})
    string(MAKE_C_IDENTIFIER ${h} name)
    set(src ${CMAKE_BINARY_DIR}/header_check/${first}/${name}.cpp)
    file(CONFIGURE OUTPUT ${src} CONTENT "#include \"${h}\"\n#include \"${h}\"\n")
    list(APPEND sources ${src})
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_library(${first}_header_check OBJECT ${sources})
  target_link_libraries(${first}_header_check PRIVATE ${libs})
  if(freestanding)
    tandem_freestanding(${first}_header_check)
    tandem_warnings(${first}_header_check)
  else()
    tandem_hosted(${first}_header_check)
  endif()
endfunction()

function(tandem_check_all_headers)
  set(pending ${PROJECT_SOURCE_DIR})
  while(pending)
    list(POP_FRONT pending dir)
    if(IS_DIRECTORY ${dir}/include)
      tandem_check_headers(${dir})
    endif()
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    list(APPEND pending ${subdirs})
  endwhile()
endfunction()
