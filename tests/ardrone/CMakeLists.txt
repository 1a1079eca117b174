# tandem_ardrone: navdata parser/writer and AT codec (pure; the fixture is a real capture).
add_executable(ardrone_tests navdata_parser_test.cpp at_commands_test.cpp)
target_link_libraries(ardrone_tests PRIVATE tandem_ardrone Catch2::Catch2WithMain)
target_compile_definitions(ardrone_tests PRIVATE TANDEM_FIXTURE_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures")
tandem_hosted(ardrone_tests)
catch_discover_tests(ardrone_tests EXTRA_ARGS -w NoTests TEST_PREFIX "host:ardrone:" PROPERTIES LABELS host)
