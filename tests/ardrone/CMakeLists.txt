# tandem_ardrone: navdata parser/writer and AT codec (pure; the fixture is a real capture).
add_executable(ardrone_tests navdata_parser_test.cpp at_commands_test.cpp)
target_link_libraries(ardrone_tests PRIVATE tandem_ardrone Catch2::Catch2WithMain)
# The path only where it is read: the other objects compile the same in every checkout.
set_property(SOURCE navdata_parser_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TANDEM_FIXTURE_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures")
tandem_hosted(ardrone_tests)
tandem_catch_tests(ardrone_tests "host:ardrone:")
