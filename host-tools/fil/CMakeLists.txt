# Firmware in the loop (host): the real leader ELF under simavr against the AR.Drone
# model. A library for the avr:firmware:* tests (tests/firmware) and bench_firmware (tests/fil).
add_library(tandem_leader_fil STATIC src/command_mapping.cpp src/rig.cpp src/tracking.cpp)
target_include_directories(tandem_leader_fil PUBLIC include)
target_link_libraries(tandem_leader_fil PUBLIC tandem_avrsim tandem_drone_model tandem_ardrone tandem_common)
tandem_hosted(tandem_leader_fil)
