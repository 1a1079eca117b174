# The drone-proxy core: navdata client, Command -> AT translation, failsafe, serial
# queueing. Pure and clock-driven (no sockets, no clock reads); host and ARM.
add_library(tandem_proxy_core STATIC
  src/command_control.cpp
  src/navdata_client.cpp
  src/proxy_args.cpp
  src/proxy_config.cpp
  src/proxy_core.cpp
  src/serial_out_queue.cpp)
target_include_directories(tandem_proxy_core PUBLIC include)
# tandem_posix for its baud table only (the set --baud accepts is the set termios sets).
target_link_libraries(tandem_proxy_core PUBLIC tandem_ardrone tandem_posix tandem_common)
tandem_hosted(tandem_proxy_core)
