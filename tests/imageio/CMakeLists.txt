add_executable(imageio_tests imageio_test.cpp)
target_link_libraries(imageio_tests PRIVATE tandem_imageio Catch2::Catch2WithMain)
tandem_hosted(imageio_tests)
catch_discover_tests(imageio_tests TEST_PREFIX "host:imageio:" PROPERTIES LABELS host)
