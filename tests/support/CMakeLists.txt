# Test support shared by the tests and benchmarks, never linked into a product (one copy
# of each helper; docs/architecture.md): synthetic operating-range scenes
# (tandem/pose/synthetic_scenes.hpp), the benches' measurement helpers
# (tandem/test/bench.hpp, linked by tandem_add_bench), the pty pair of the real-process
# tests (tandem/test/pty.hpp), the leader's waypoint lists (tandem/test/waypoints.hpp),
# and the vector programs' Rng/Digest/Line (tandem/test/vectors.hpp: freestanding, the
# AVR and ARM sub-builds add this include folder by path). The subprocess helpers
# (cli_run.hpp, process.hpp) are included by path.
add_library(tandem_test_support INTERFACE)
target_include_directories(tandem_test_support INTERFACE include)
target_link_libraries(tandem_test_support INTERFACE tandem_common tandem_camera tandem_geometry)

# The counting global operator new of the no-heap-per-frame tests (tandem/test/alloc_counter.hpp).
add_library(tandem_alloc_counter OBJECT src/alloc_counter.cpp)
target_include_directories(tandem_alloc_counter PUBLIC include)
tandem_hosted(tandem_alloc_counter)
