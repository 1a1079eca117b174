# Following control: PID, low-pass and pose filters, the following controller (paper and
# improved variants) and the supervisor state machine. Pure: no I/O, no clocks.
add_library(tandem_follower_control STATIC
  src/pid.cpp
  src/low_pass_filter.cpp
  src/pose_filter.cpp
  src/controller.cpp
  src/supervisor.cpp
)
target_include_directories(tandem_follower_control PUBLIC include)
target_link_libraries(tandem_follower_control PUBLIC Eigen3::Eigen tandem_common)
tandem_hosted(tandem_follower_control)
