# cmake "-DCOMMAND=prog|arg|..." -DEXIT=<status> "-DEXPECT=<regex>" [-DENV=NAME=VALUE]
#       -P expect_exit.cmake
# Runs COMMAND (with ENV set) and fails unless it exits with EXIT and its output
# (stdout + stderr) matches EXPECT.
string(REPLACE "|" ";" cmd "${COMMAND}")
if(ENV)
  set(cmd ${CMAKE_COMMAND} -E env "${ENV}" ${cmd})
endif()
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out
                TIMEOUT 120)
message(STATUS "exit ${rc}, output:\n${out}")
if(NOT rc STREQUAL "${EXIT}")
  message(FATAL_ERROR "exit status ${rc}, expected ${EXIT}")
endif()
if(NOT out MATCHES "${EXPECT}")
  message(FATAL_ERROR "output does not match '${EXPECT}'")
endif()
