# Test support shared by the tests and benchmarks, never linked into a product: synthetic
# operating-range scenes (tandem/pose/synthetic_scenes.hpp); the subprocess helpers
# (cli_run.hpp, process.hpp) are included by path.
add_library(tandem_test_support INTERFACE)
target_include_directories(tandem_test_support INTERFACE include)
target_link_libraries(tandem_test_support INTERFACE tandem_camera tandem_geometry)
