# `tandem deploy`: the on-drone plan (pure) and the FTP/telnet clients on libcurl.
find_package(CURL REQUIRED)
add_library(tandem_deploy STATIC src/deploy_plan.cpp src/net_clients.cpp src/telnet_client.cpp)
target_include_directories(tandem_deploy PUBLIC include)
target_link_libraries(tandem_deploy PRIVATE CURL::libcurl)
tandem_hosted(tandem_deploy)
