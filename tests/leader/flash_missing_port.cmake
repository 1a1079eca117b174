# tandem flash with a port that does not exist: exit 2 and a clear message, avrdude
# never started.
execute_process(COMMAND ${CMD} flash --port /nonexistent/ttyUSB9 --hex ${HEX} --avrdude /nonexistent/avrdude
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "exit ${rc}, expected 2\n${out}${err}")
endif()
if(NOT err MATCHES "tandem flash: serial port /nonexistent/ttyUSB9 does not exist")
  message(FATAL_ERROR "unexpected message: ${err}")
endif()
if(out MATCHES "avrdude" OR err MATCHES "\\+ ")
  message(FATAL_ERROR "avrdude must not run: ${out}${err}")
endif()
message(STATUS "ok: ${err}")
