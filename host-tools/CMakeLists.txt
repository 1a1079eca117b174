# Host tools: libraries used by tests and the simulation, and the `tandem` CLI.
add_subdirectory(avrsim)
add_subdirectory(drone-model)
add_subdirectory(drone-sim)
add_subdirectory(navdump)
add_subdirectory(serial-tools)
add_subdirectory(deploy)
add_subdirectory(protocol)
add_subdirectory(tandem)
