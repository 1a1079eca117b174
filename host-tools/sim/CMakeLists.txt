# The closed-loop simulation of leader and follower (docs/simulation.md): scenario
# loader, lockstep loop (leader ELF under simavr, renderer, follower core, drone-proxy
# core + AR.Drone emulator), metrics in the paper's table format.
# The scenario loader alone (yaml-cpp only), so its fuzz target (tests/fuzz) does not
# build the whole loop.
add_library(tandem_sim_scenario STATIC src/scenario.cpp)
target_include_directories(tandem_sim_scenario PUBLIC include)
target_link_libraries(tandem_sim_scenario PRIVATE yaml-cpp)
tandem_hosted(tandem_sim_scenario)

add_library(tandem_sim STATIC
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
  PUBLIC tandem_sim_scenario tandem_follower_pipeline tandem_render Eigen3::Eigen
         tandem_leader_fil tandem_proxy_core tandem_drone_sim
  PRIVATE tandem_leader_core yaml-cpp nlohmann_json::nlohmann_json)
tandem_hosted(tandem_sim)
