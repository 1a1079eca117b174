# Pose: P3P solvers (inscribed-angle, its sampled reference, Lambda Twist) and the
# PoseEstimator (correspondences, disambiguation, frames). Pure: no I/O, no OpenCV.
add_library(tandem_pose STATIC
  src/p3p.cpp src/inscribed_angle_p3p.cpp src/lambda_twist_p3p.cpp src/plausibility.cpp
  src/sphere_projection.cpp src/relative_pose.cpp src/pose_estimator.cpp)
target_include_directories(tandem_pose PUBLIC include)
target_link_libraries(tandem_pose PUBLIC Eigen3::Eigen tandem_camera tandem_geometry)
tandem_hosted(tandem_pose)

# Synthetic operating-range scenes for the tests and the benchmark (never linked into
# the follower).
add_library(tandem_pose_synthetic INTERFACE)
target_include_directories(tandem_pose_synthetic INTERFACE synthetic/include)
target_link_libraries(tandem_pose_synthetic INTERFACE tandem_camera tandem_geometry)

# The P3P benchmark (make bench). OpenCV is an optional baseline only: found quietly,
# linked into this program alone, never into a follower library.
add_executable(bench_p3p bench/bench_p3p.cpp)
target_link_libraries(bench_p3p PRIVATE tandem_pose tandem_pose_synthetic)
tandem_hosted(bench_p3p)
tandem_add_bench(bench_p3p)
find_package(OpenCV QUIET COMPONENTS core calib3d)
if(OpenCV_FOUND)
  target_compile_definitions(bench_p3p PRIVATE TANDEM_HAVE_OPENCV=1)
  target_include_directories(bench_p3p SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(bench_p3p PRIVATE ${OpenCV_LIBS})
endif()
