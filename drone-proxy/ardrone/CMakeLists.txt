# Pure AR.Drone protocol library (no I/O): navdata types, options, parser and writer, the
# AT command codec, and the conversion to NavState. Builds for the host and for ARM.
add_library(tandem_ardrone STATIC
  src/at_commands.cpp
  src/navdata_options.cpp
  src/navdata_parser.cpp
  src/navdata_writer.cpp
  src/navstate_conversion.cpp)
target_include_directories(tandem_ardrone PUBLIC include)
target_link_libraries(tandem_ardrone PUBLIC tandem_common)
tandem_hosted(tandem_ardrone)
