# drone-proxy: runs on both AR.Drones (static armel) and natively for tests.
add_subdirectory(ardrone)
add_subdirectory(core)
add_subdirectory(runtime)
