# tandem_follower_bundle(<name> <program target> <out dir> LIB_DIRS <dir>... [ALL]): a
# custom target <name> that makes <out dir> the self-contained bundle of the program
# (cmake/make_bundle.cmake): launcher `follower`, bin/follower, lib/ with its ELF loader
# and shared libraries taken from LIB_DIRS, bundle.txt saying where each came from.
function(tandem_follower_bundle name tgt out)
  cmake_parse_arguments(PARSE_ARGV 3 arg "ALL" "" "LIB_DIRS")
  string(REPLACE ";" "|" dirs "${arg_LIB_DIRS}")
  set(launcher ${PROJECT_SOURCE_DIR}/follower/runtime/bundle/follower.in)
  set(script ${PROJECT_SOURCE_DIR}/cmake/make_bundle.cmake)
  add_custom_command(OUTPUT ${out}/bundle.txt
    COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:${tgt}> -DOUT=${out} -DLAUNCHER=${launcher}
            "-DLIB_DIRS=${dirs}" -P ${script}
    DEPENDS ${tgt} $<TARGET_FILE:${tgt}> ${launcher} ${script}
    COMMENT "Bundling ${tgt} into ${out}"
    VERBATIM)
  if(arg_ALL)
    add_custom_target(${name} ALL DEPENDS ${out}/bundle.txt)
  else()
    add_custom_target(${name} DEPENDS ${out}/bundle.txt)
  endif()
endfunction()
