# Host tools for the leader: the parameter table as documentation (docs/firmware.md) and
# parameters over a serial line (tandem param, on the one serial layer tandem_posix).
add_library(tandem_leader_tools STATIC src/param_client.cpp src/param_doc.cpp)
target_include_directories(tandem_leader_tools PUBLIC include)
target_link_libraries(tandem_leader_tools PUBLIC tandem_leader_core tandem_posix tandem_common)
tandem_hosted(tandem_leader_tools)
