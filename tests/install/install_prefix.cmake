# cmake -DBUILD=<build tree> -DPREFIX=<empty dir to install to> -DVERSION=<x.y.z> -P install_prefix.cmake
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}${err}")
endif()
foreach(f bin/tandem share/tandem/tandem-data share/tandem/host-tools/sim/scenarios/hover.yaml
          share/tandem/follower/config/follower.yaml share/tandem/scripts/plot-follower-log)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
execute_process(COMMAND ${PREFIX}/bin/tandem --version RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^tandem ${VERSION}")
  message(FATAL_ERROR "installed tandem --version: exit ${rc}: ${out}")
endif()
# Scenario names are looked up in the install, not in the source tree.
execute_process(COMMAND ${PREFIX}/bin/tandem sim no-such-scenario
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "${PREFIX}/share/tandem/host-tools/sim/scenarios/no-such-scenario")
  message(FATAL_ERROR "installed tandem sim looks elsewhere for scenarios: exit ${rc}: ${err}")
endif()
file(REMOVE_RECURSE ${PREFIX})
message(STATUS "installed and ran: ${out}")
