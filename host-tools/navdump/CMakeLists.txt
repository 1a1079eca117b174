# `tandem navdump`: navdata from raw packet files and pcap/pcapng captures (libpcap).
add_library(tandem_navdump STATIC src/format.cpp src/sources.cpp)
target_include_directories(tandem_navdump PUBLIC include)
target_link_libraries(tandem_navdump PUBLIC tandem_ardrone nlohmann_json::nlohmann_json PRIVATE PkgConfig::PCAP)
tandem_hosted(tandem_navdump)
