# The leader's logic: odometry, trajectories, control, mission, parameters, and the
# application that ties them to the protocol. Freestanding C++14 with no I/O; the host
# build is what the unit tests (tests/leader) use.
add_library(tandem_leader_core STATIC
  src/angles.cpp
  src/arith.cpp
  src/controller.cpp
  src/leader.cpp
  src/mission.cpp
  src/motion_profile.cpp
  src/odometry.cpp
  src/params.cpp
  src/trajectory.cpp
  src/waypoint_list.cpp
)
if(TANDEM_TARGET STREQUAL "host")
  target_sources(tandem_leader_core PRIVATE src/param_info.cpp)  # names: host tools only
endif()
target_include_directories(tandem_leader_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tandem_leader_core PUBLIC tandem_common)
tandem_freestanding(tandem_leader_core)
tandem_warnings(tandem_leader_core)
# Flash is the budget on the AVR (cmake/TandemTarget.cmake; measured with avr-size:
# shared prologues -6 %, the inlining limit -2 %, the rest about -1 %).
tandem_avr_size_options(tandem_leader_core)
