# tandem flash refuses what it cannot flash before avrdude runs: exit 2, the reason on
# stderr, no avrdude command printed or started. The real run checks the port; it and the
# dry run both check the image (exists, valid Intel hex, fits the part).
#   cmake -DCMD=<tandem> -DDIR=<tests/leader> -P flash_refusals.cmake
function(expect_refused why)
  execute_process(COMMAND ${CMD} flash ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${ARGN}: exit ${rc}, expected 2\n${out}${err}")
  endif()
  if(NOT err MATCHES "${why}")
    message(FATAL_ERROR "${ARGN}: unexpected message: ${err}")
  endif()
  if(out MATCHES "avrdude" OR err MATCHES "\\+ ")
    message(FATAL_ERROR "${ARGN}: avrdude must not run or be printed: ${out}${err}")
  endif()
  message(STATUS "refused: ${err}")
endfunction()

expect_refused("tandem flash: serial port /nonexistent/ttyUSB9 does not exist"
               --port /nonexistent/ttyUSB9 --hex ${DIR}/tiny.hex --avrdude /nonexistent/avrdude)
expect_refused("tandem flash: firmware image /nonexistent/leader.hex not found \\(build it first: make firmware\\)"
               --dry-run --hex /nonexistent/leader.hex)
expect_refused("firmware image ${DIR}/beyond-64k.hex does not fit: it ends at byte 65552, the m644p has 65536 bytes"
               --dry-run --programmer usbasp --part m644p --hex ${DIR}/beyond-64k.hex)
expect_refused("is not valid Intel hex: line 1: not an Intel hex record"
               --dry-run --hex ${DIR}/CMakeLists.txt)
expect_refused("unknown part 'm328p'" --dry-run --part m328p --hex ${DIR}/tiny.hex)
execute_process(COMMAND ${CMD} flash --dry-run --part m1284p --hex ${DIR}/beyond-64k.hex
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^avrdude -p m1284p")
  message(FATAL_ERROR "an image that fits the 1284P was refused (exit ${rc}): ${out}${err}")
endif()
