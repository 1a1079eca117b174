# Pose: P3P solvers (inscribed-angle, its sampled reference, the Lambda Twist and Ding
# re-implementations) and the PoseEstimator (correspondences, disambiguation, frames).
# Pure: no I/O, no OpenCV.
add_library(tandem_pose STATIC
  src/p3p.cpp src/inscribed_angle_p3p.cpp src/lambda_twist_p3p.cpp src/ding_p3p.cpp
  src/plausibility.cpp src/sphere_projection.cpp src/relative_pose.cpp src/pose_estimator.cpp)
target_include_directories(tandem_pose PUBLIC include)
target_link_libraries(tandem_pose PUBLIC Eigen3::Eigen tandem_camera tandem_geometry)
tandem_hosted(tandem_pose)
