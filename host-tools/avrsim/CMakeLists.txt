# simavr harness (host side). The AVR side, the .mmcu tag, is tandem_avr_simavr_tag()
# in cmake/TandemTarget.cmake with its source in firmware-leader/avr/simavr_mmcu.c.
add_library(tandem_avrsim STATIC src/simulator.cpp)
target_include_directories(tandem_avrsim PUBLIC include)
target_link_libraries(tandem_avrsim PUBLIC PkgConfig::SIMAVR)
tandem_hosted(tandem_avrsim)
