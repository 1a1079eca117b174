# cmake -DBINARY=<program> -DOUT=<dir> -DLAUNCHER=<template> -DLIB_DIRS=<dir|dir...>
#       [-DREADELF=readelf] -P make_bundle.cmake
# A self-contained program bundle (docs/follower.md, IIDC on the board):
#   OUT/follower         the launcher: OUT/lib/<loader> --library-path OUT/lib OUT/bin/follower
#   OUT/bin/follower     the program
#   OUT/lib/             its ELF interpreter and every shared library it needs, recursively
#                        (DT_NEEDED), copied from the first of LIB_DIRS that has it
#   OUT/bundle.txt       where each file came from
# A library found in no LIB_DIRS is an error naming it.
cmake_minimum_required(VERSION 3.25)
if(NOT READELF)
  set(READELF readelf)
endif()
string(REPLACE "|" ";" LIB_DIRS "${LIB_DIRS}")

function(needed_of elf out)
  execute_process(COMMAND ${READELF} -d ${elf} OUTPUT_VARIABLE dyn RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "make_bundle: ${READELF} -d ${elf} failed")
  endif()
  string(REGEX MATCHALL "\\(NEEDED\\)[^[]*\\[[^]]+\\]" lines "${dyn}")
  set(names)
  foreach(l ${lines})
    string(REGEX REPLACE ".*\\[([^]]+)\\]" "\\1" n "${l}")
    list(APPEND names ${n})
  endforeach()
  set(${out} ${names} PARENT_SCOPE)
endfunction()

execute_process(COMMAND ${READELF} -l ${BINARY} OUTPUT_VARIABLE phdrs)
if(NOT phdrs MATCHES "program interpreter: ([^]]+)\\]")
  message(FATAL_ERROR "make_bundle: ${BINARY} has no ELF interpreter (a static program needs no bundle)")
endif()
get_filename_component(loader ${CMAKE_MATCH_1} NAME)

file(REMOVE_RECURSE ${OUT}/bin ${OUT}/lib)
file(MAKE_DIRECTORY ${OUT}/bin ${OUT}/lib)
needed_of(${BINARY} queue)
list(APPEND queue ${loader})
set(done)
set(manifest "bin/follower <- ${BINARY}\n")
while(queue)
  list(POP_FRONT queue name)
  if(name IN_LIST done)
    continue()
  endif()
  list(APPEND done ${name})
  set(found)
  foreach(d ${LIB_DIRS})
    if(EXISTS ${d}/${name})
      file(REAL_PATH ${d}/${name} found)
      break()
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "make_bundle: ${name} (needed by ${BINARY}) is in none of ${LIB_DIRS}")
  endif()
  file(COPY_FILE ${found} ${OUT}/lib/${name})
  string(APPEND manifest "lib/${name} <- ${found}\n")
  needed_of(${found} more)
  list(APPEND queue ${more})
endwhile()
file(COPY_FILE ${BINARY} ${OUT}/bin/follower)
configure_file(${LAUNCHER} ${OUT}/follower @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)
file(WRITE ${OUT}/bundle.txt "${manifest}")
