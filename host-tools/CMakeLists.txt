# Host tools: libraries used by tests and the simulation, and the `tandem` CLI.
add_subdirectory(avrsim)
add_subdirectory(imageio)
add_subdirectory(render)
add_subdirectory(protocol)
add_subdirectory(tandem)
