# Leader firmware: the pure core (host + AVR), the thin AVR runtime, and on the host the
# firmware-in-the-loop rig (simavr + the AR.Drone model) with its benchmark.
add_subdirectory(core)
add_subdirectory(vectors)
if(TANDEM_TARGET STREQUAL "avr")
  add_subdirectory(avr)
elseif(TANDEM_TARGET STREQUAL "host")
  add_subdirectory(fil)
endif()
