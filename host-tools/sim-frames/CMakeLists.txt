# The renderer side of the follower's sim: camera (frames over a Unix-domain socket).
add_library(tandem_sim_frames STATIC src/sim_frame_writer.cpp)
target_include_directories(tandem_sim_frames PUBLIC include)
target_link_libraries(tandem_sim_frames PUBLIC tandem_vision PRIVATE tandem_follower_runtime)
tandem_hosted(tandem_sim_frames)
