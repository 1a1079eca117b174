# Pure AR.Drone protocol library (no I/O): navdata types, conversion to NavState, and
# (drone-proxy work) the navdata and AT codecs. Builds for the host and for ARM.
add_library(tandem_ardrone STATIC src/navstate_conversion.cpp)
target_include_directories(tandem_ardrone PUBLIC include)
target_link_libraries(tandem_ardrone PUBLIC tandem_common)
tandem_hosted(tandem_ardrone)
