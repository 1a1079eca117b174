# The closed-loop simulation of leader and follower (docs/simulation.md): scenario
# loader, lockstep loop (leader ELF under simavr, renderer, follower core, drone-proxy
# core + AR.Drone emulator), metrics in the paper's table format.
add_library(tandem_sim STATIC
  src/scenario.cpp
  src/metrics.cpp
  src/vehicles.cpp
  src/camera_view.cpp
  src/closed_loop.cpp
  src/log_csv.cpp
  src/report.cpp
  src/follower_setup.cpp
)
target_include_directories(tandem_sim PUBLIC include)
target_link_libraries(tandem_sim
  PUBLIC tandem_follower_pipeline tandem_render Eigen3::Eigen
         tandem_leader_fil tandem_proxy_core tandem_drone_sim
  PRIVATE tandem_leader_core yaml-cpp nlohmann_json::nlohmann_json)
tandem_hosted(tandem_sim)
