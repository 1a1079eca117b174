# `tandem deploy`: the on-drone plan (pure) and minimal FTP/telnet clients.
add_library(tandem_deploy STATIC src/deploy_plan.cpp src/net_clients.cpp)
target_include_directories(tandem_deploy PUBLIC include)
tandem_hosted(tandem_deploy)
