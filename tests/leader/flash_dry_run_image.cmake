# tandem flash --dry-run checks the image as the real run does: a missing image and one
# that does not fit the part exit 2 with the reason and print no avrdude command; an image
# that fits prints it.
function(expect_refused why)
  execute_process(COMMAND ${CMD} flash --dry-run ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${ARGN}: exit ${rc}, expected 2\n${out}${err}")
  endif()
  if(NOT err MATCHES "${why}")
    message(FATAL_ERROR "${ARGN}: unexpected message: ${err}")
  endif()
  if(out MATCHES "avrdude")
    message(FATAL_ERROR "${ARGN}: printed a command for an image it cannot flash: ${out}")
  endif()
  message(STATUS "refused: ${err}")
endfunction()

expect_refused("tandem flash: firmware image /nonexistent/leader.hex not found \\(build it first: make firmware\\)"
               --hex /nonexistent/leader.hex)
expect_refused("firmware image ${DIR}/beyond-64k.hex does not fit: it ends at byte 65552, the m644p has 65536 bytes"
               --programmer usbasp --part m644p --hex ${DIR}/beyond-64k.hex)
expect_refused("is not valid Intel hex: line 1: not an Intel hex record"
               --hex ${DIR}/CMakeLists.txt)
expect_refused("unknown part 'm328p'" --part m328p --hex ${DIR}/tiny.hex)
execute_process(COMMAND ${CMD} flash --dry-run --part m1284p --hex ${DIR}/beyond-64k.hex
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^avrdude -p m1284p")
  message(FATAL_ERROR "an image that fits the 1284P was refused (exit ${rc}): ${out}${err}")
endif()
