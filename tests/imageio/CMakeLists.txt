add_executable(imageio_tests imageio_test.cpp)
target_link_libraries(imageio_tests PRIVATE tandem_imageio Catch2::Catch2WithMain z)
tandem_hosted(imageio_tests)
tandem_catch_tests(imageio_tests "host:imageio:")
