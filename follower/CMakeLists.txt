# Follower: pure libraries (camera model, vision, pose, control) and its runtime.
add_subdirectory(camera)
add_subdirectory(geometry)
add_subdirectory(pose)
add_subdirectory(vision)
add_subdirectory(control)
add_subdirectory(pipeline)
