# Host tools: libraries used by tests and the simulation, and the `tandem` CLI.
add_subdirectory(avrsim)
add_subdirectory(drone-model)
add_subdirectory(flash)
add_subdirectory(leader-tools)
add_subdirectory(protocol)
add_subdirectory(tandem)
