# cmake -DBUILD=<build tree> -DPREFIX=<empty dir to install to> -DVERSION=<x.y.z>
#       -DLEADER_ELF=<the build's leader ELF, which may not exist> -P install_prefix.cmake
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
execute_process(COMMAND ${PREFIX}/bin/tandem --version RESULT_VARIABLE rc OUTPUT_VARIABLE version)
if(NOT rc EQUAL 0 OR NOT version MATCHES "^tandem ${VERSION}")
  message(FATAL_ERROR "installed tandem --version: exit ${rc}: ${version}")
endif()
# Scenario names are looked up in the install, not in the source tree.
execute_process(COMMAND ${PREFIX}/bin/tandem sim no-such-scenario
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "${PREFIX}/share/tandem/host-tools/sim/scenarios/no-such-scenario")
  message(FATAL_ERROR "installed tandem sim looks elsewhere for scenarios: exit ${rc}: ${err}")
endif()
# The leader ELF: `tandem sim` without --leader-elf flies the installed copy (a short
# hover); with the copy gone it names that path, not the build tree's.
set(installed_elf ${PREFIX}/share/tandem/firmware/leader.elf)
if(EXISTS ${LEADER_ELF})
  if(NOT EXISTS ${installed_elf})
    message(FATAL_ERROR "not installed: ${installed_elf} (the build has ${LEADER_ELF})")
  endif()
  execute_process(COMMAND ${PREFIX}/bin/tandem sim hover --seed 1 --set duration_s=2 --quiet
                          --out ${PREFIX}/run
                  RESULT_VARIABLE rc OUTPUT_VARIABLE sim_out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${PREFIX}/run/log.csv)
    message(FATAL_ERROR "installed tandem sim hover: exit ${rc}: ${sim_out}${err}")
  endif()
  file(REMOVE ${installed_elf})
else()
  message(STATUS "no leader ELF in this build (${LEADER_ELF}): checking the lookup path only")
endif()
execute_process(COMMAND ${PREFIX}/bin/tandem sim hover --seed 1 --set duration_s=2 --quiet
                        --out ${PREFIX}/run
                RESULT_VARIABLE rc OUTPUT_VARIABLE sim_out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "leader firmware ${installed_elf} not found")
  message(FATAL_ERROR "installed tandem sim looks elsewhere for the leader ELF: exit ${rc}: ${err}")
endif()
file(REMOVE_RECURSE ${PREFIX})
message(STATUS "installed and ran: ${version}")
