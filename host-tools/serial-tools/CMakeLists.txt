# Bench tools for the serial link (`tandem send`, `tandem monitor`): libserialport port,
# message text and Command construction.
add_library(tandem_serial_tools STATIC src/message_text.cpp src/serial_port.cpp src/uart_text.cpp)
target_include_directories(tandem_serial_tools PUBLIC include)
target_link_libraries(tandem_serial_tools PUBLIC tandem_common PRIVATE PkgConfig::SERIALPORT)
tandem_hosted(tandem_serial_tools)
