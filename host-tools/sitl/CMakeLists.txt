# Real-binary software-in-the-loop (`tandem sitl`, docs/sitl.md): pure parts (process
# plan, fault schedule, impairments, line taps, status line, metrics) and the supervisor
# that runs the shipped programs as processes (emulators, drone-proxies, follower) with
# the leader firmware under simavr, the scene renderer and the relays as its threads.
add_library(tandem_sitl STATIC
  src/faults.cpp
  src/impairments.cpp
  src/plan.cpp
  src/status.cpp
  src/metrics.cpp
  src/line_tap.cpp
  src/child.cpp
  src/pty_pair.cpp
  src/udp_relay.cpp
  src/avr_bridge.cpp
  src/scene.cpp
  src/supervisor.cpp
  src/run.cpp
  src/run_loop.cpp
  src/run_report.cpp
)
target_include_directories(tandem_sitl PUBLIC include)
target_link_libraries(tandem_sitl
  PUBLIC tandem_common tandem_sim tandem_follower_pipeline Eigen3::Eigen
  PRIVATE tandem_avrsim tandem_render tandem_sim_frames tandem_drone_sim
          nlohmann_json::nlohmann_json util)
tandem_hosted(tandem_sitl)
