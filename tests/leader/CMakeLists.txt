# Host unit tests of the leader's pure core (firmware-leader/core, host build).
add_executable(leader_tests
  controller_test.cpp
  leader_app_test.cpp
  mission_test.cpp
  odometry_test.cpp
  params_test.cpp
  trajectory_test.cpp
)
target_link_libraries(leader_tests PRIVATE tandem_leader_core Catch2::Catch2WithMain)
tandem_hosted(leader_tests)
catch_discover_tests(leader_tests TEST_PREFIX "host:leader:" PROPERTIES LABELS host)
