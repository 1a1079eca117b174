# Flashing the leader firmware with avrdude: the command line, checked before it runs
# (tandem flash, make flash).
add_library(tandem_flash STATIC src/avrdude.cpp src/intel_hex.cpp)
target_include_directories(tandem_flash PUBLIC include)
tandem_hosted(tandem_flash)
