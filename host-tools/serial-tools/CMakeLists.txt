# Bench tools for the serial link (`tandem send`, `tandem monitor`): message text and
# Command construction. The port itself is the one serial layer, tandem_posix.
add_library(tandem_serial_tools STATIC src/message_text.cpp src/uart_text.cpp)
target_include_directories(tandem_serial_tools PUBLIC include)
target_link_libraries(tandem_serial_tools PUBLIC tandem_posix tandem_common)
tandem_hosted(tandem_serial_tools)
