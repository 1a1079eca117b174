# POSIX runtime pieces shared by the Linux programs (drone-proxy on armel, the follower
# on armhf, the host tools): the one termios serial port and its one baud table.
add_library(tandem_posix STATIC src/serial_port.cpp)
target_include_directories(tandem_posix PUBLIC include)
tandem_hosted(tandem_posix)
