# cmake -DREFERENCE=<native program> -DTARGET=<command|arg|arg...> -P compare_output.cmake
# Runs both; fails unless both exit 0 and print byte-identical output.
string(REPLACE "|" ";" TARGET "${TARGET}")
execute_process(COMMAND ${REFERENCE} OUTPUT_VARIABLE ref RESULT_VARIABLE ref_rc)
execute_process(COMMAND ${TARGET} OUTPUT_VARIABLE got RESULT_VARIABLE got_rc)
if(NOT ref_rc EQUAL 0)
  message(FATAL_ERROR "reference ${REFERENCE} failed (${ref_rc}):\n${ref}")
endif()
if(NOT got_rc EQUAL 0)
  message(FATAL_ERROR "target ${TARGET} failed (${got_rc}):\n${got}")
endif()
if(NOT ref STREQUAL got)
  message(FATAL_ERROR "outputs differ: results are not bit-identical across targets.\n"
                      "--- native ---\n${ref}\n--- target ---\n${got}")
endif()
string(REGEX MATCHALL "group [^\r\n]*" groups "${got}")
list(LENGTH groups n)
message(STATUS "identical output, ${n} vector groups")
