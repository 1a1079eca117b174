# Host-side protocol tooling: documentation tables and the link budget from the schema.
add_library(tandem_protocol_tools STATIC src/protocol_doc.cpp)
target_include_directories(tandem_protocol_tools PUBLIC include)
target_link_libraries(tandem_protocol_tools PUBLIC tandem_common)
tandem_hosted(tandem_protocol_tools)
