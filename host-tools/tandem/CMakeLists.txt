# The `tandem` host CLI. Verbs: one verb_<name>.cpp each (see verbs.hpp).
add_executable(tandem
  main.cpp
  verb_protocol.cpp
  doc_subcommand.cpp
  verb_avr_run.cpp
  verb_drone_sim.cpp
  verb_navdump.cpp
  verb_send.cpp
  serial_options.cpp
  verb_monitor.cpp
  verb_deploy.cpp
  verb_deploy_follower.cpp
  verb_replay_log.cpp
  verb_flash.cpp
  verb_param.cpp
  verb_render.cpp
  verb_detect.cpp
  verb_calibrate_color.cpp
  verb_pose.cpp
  verb_bench.cpp
  verb_sim.cpp
  verb_sitl.cpp
  frame_inputs.cpp
  vision_options.cpp
  detection_json.cpp
  truth_labels.cpp
  detection_report.cpp
  annotate_output.cpp
  pose_truth.cpp
  render_outputs.cpp
  data_root.cpp
)
target_link_libraries(tandem PRIVATE CLI11::CLI11 tandem_protocol_tools tandem_avrsim
  tandem_drone_sim tandem_navdump tandem_serial_tools tandem_deploy tandem_follower_deploy
  tandem_proxy_core tandem_flash tandem_leader_tools tandem_render tandem_imageio tandem_vision
  tandem_pose tandem_follower_pipeline tandem_annotate tandem_sim tandem_sitl
  nlohmann_json::nlohmann_json)
tandem_hosted(tandem)
# Where `tandem sim` finds scenarios, the follower config and the leader ELF by default;
# `tandem sitl` also the armel drone-proxy and the armhf follower.
if(TANDEM_CROSS)
  set(TANDEM_DEFAULT_LEADER_ELF "${TANDEM_SUB_AVR}/leader.elf")
  set(TANDEM_DEFAULT_PROXY_ARMEL "${TANDEM_SUB_ARM}/drone-proxy")
  set(TANDEM_DEFAULT_FOLLOWER_ARMHF "${TANDEM_SUB_ARMHF}/follower")
else()
  set(TANDEM_DEFAULT_LEADER_ELF "${CMAKE_SOURCE_DIR}/build/avr/bin/leader.elf")
  set(TANDEM_DEFAULT_PROXY_ARMEL "${CMAKE_SOURCE_DIR}/build/arm/bin/drone-proxy")
  set(TANDEM_DEFAULT_FOLLOWER_ARMHF "${CMAKE_SOURCE_DIR}/build/host/sub-armhf/bin/follower")
endif()
# Scenarios, follower/config and scripts are found through data_root(): the install's
# share/tandem, else this source tree; the leader ELF through default_leader_elf(). These
# absolute paths go only to the two files that read them, so the other objects compile the
# same in every checkout (ccache shares them).
set_property(SOURCE data_root.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TANDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TANDEM_DEFAULT_LEADER_ELF="${TANDEM_DEFAULT_LEADER_ELF}")
set_property(SOURCE verb_sitl.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  TANDEM_DEFAULT_LEADER_ELF="${TANDEM_DEFAULT_LEADER_ELF}"
  TANDEM_DEFAULT_PROXY_ARMEL="${TANDEM_DEFAULT_PROXY_ARMEL}"
  TANDEM_DEFAULT_FOLLOWER_ARMHF="${TANDEM_DEFAULT_FOLLOWER_ARMHF}"
  TANDEM_DEFAULT_PROXY_NATIVE="$<TARGET_FILE:drone-proxy>"
  TANDEM_DEFAULT_FOLLOWER="$<TARGET_FILE:follower>")

# `tandem --version`: the project version, and `git describe` of the source tree when it is
# a git checkout (taken at configure time; empty otherwise). Only main.cpp sees it, so a
# new commit recompiles one file.
find_package(Git QUIET)
set(TANDEM_GIT_DESCRIBE "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE TANDEM_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE git_rc ERROR_QUIET)
  if(NOT git_rc EQUAL 0)
    set(TANDEM_GIT_DESCRIBE "")
  endif()
endif()
set_source_files_properties(main.cpp PROPERTIES COMPILE_DEFINITIONS
  "TANDEM_VERSION=\"${PROJECT_VERSION}\";TANDEM_GIT_DESCRIBE=\"${TANDEM_GIT_DESCRIBE}\"")

# `cmake --install build/host --prefix DIR`: DIR/bin/tandem, and under DIR/share/tandem the
# data files the verbs read, at their source-tree paths (data_root.cpp); the marker file
# tells an installed tandem to use them. Tested by host:install:prefix.
install(TARGETS tandem RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/host-tools/sim/scenarios
        DESTINATION share/tandem/host-tools/sim)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/follower/config DESTINATION share/tandem/follower)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot-follower-log DESTINATION share/tandem/scripts)
# The leader ELF `tandem sim` flies (default_leader_elf()), when this build has one: the AVR
# sub-build's, or build/avr's without the sub-builds.
install(FILES ${TANDEM_DEFAULT_LEADER_ELF} DESTINATION share/tandem/firmware OPTIONAL)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/tandem-data "tandem ${PROJECT_VERSION}: data for an installed tandem\n")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tandem-data DESTINATION share/tandem)
