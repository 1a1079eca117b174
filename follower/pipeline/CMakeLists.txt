# The follower pipeline: FramePipeline (detector -> PoseEstimator -> one FrameStatus) and
# Follower (pipeline + filter + controller + supervisor -> Command), its YAML config and
# CSV record. Pure: no I/O, no clocks, no heap allocation per frame.
add_library(tandem_follower_pipeline STATIC
  src/frame_pipeline.cpp
  src/detector_config.cpp
  src/follower.cpp
  src/follower_config.cpp
  src/csv_record.cpp
)
target_include_directories(tandem_follower_pipeline PUBLIC include)
target_link_libraries(tandem_follower_pipeline
  PUBLIC tandem_follower_control tandem_vision tandem_pose tandem_camera tandem_geometry
         tandem_common Eigen3::Eigen
  PRIVATE yaml-cpp)
tandem_hosted(tandem_follower_pipeline)
