# Leader firmware: the pure core (host + AVR) and the thin AVR runtime. It depends on
# common/ only; the host harness (firmware in the loop) is host-tools/fil, its tests and
# the leader-core vectors are under tests/.
add_subdirectory(core)
if(TANDEM_TARGET STREQUAL "avr")
  add_subdirectory(avr)
endif()
