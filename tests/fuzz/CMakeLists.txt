# Fuzz targets for every parser that takes outside bytes (docs/reliability.md), each
# with a seed corpus in corpus/<name>/.
# - host build (g++): each target is linked with replay_main.cpp and `ctest` replays
#   its corpus once (host:fuzz:<name>:replay).
# - fuzz preset (clang 14, TANDEM_FUZZ=ON): linked with libFuzzer (+ ASan/UBSan from
#   the preset's flags); scripts/fuzz runs them (`make fuzz FUZZ_SECONDS=N`).
set(TANDEM_FUZZ_TARGETS navdata at_emulator frame_receiver proxy_core proxy_config yaml image
    navdump follower_config scenario)
set(libs_navdata tandem_ardrone)
set(libs_at_emulator tandem_drone_sim tandem_ardrone)
set(libs_frame_receiver tandem_common)
set(libs_proxy_core tandem_proxy_core)
set(libs_proxy_config tandem_proxy_core)
set(libs_yaml tandem_camera tandem_geometry)
set(libs_image tandem_imageio)
set(libs_navdump tandem_navdump)
set(libs_follower_config tandem_follower_pipeline)
set(libs_scenario tandem_sim_scenario)

add_custom_target(fuzz-targets)
foreach(t ${TANDEM_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE ${libs_${t}})
  tandem_hosted(fuzz_${t})
  add_dependencies(fuzz-targets fuzz_${t})
  if(TANDEM_FUZZ)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${t} PRIVATE replay_main.cpp)
    add_test(NAME host:fuzz:${t}:replay
             COMMAND fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(host:fuzz:${t}:replay PROPERTIES LABELS host TIMEOUT 120)
  endif()
endforeach()

# The seed generator (host build only; its output is committed under corpus/).
if(NOT TANDEM_FUZZ)
  add_executable(fuzz_make_seeds make_seeds.cpp)
  target_link_libraries(fuzz_make_seeds PRIVATE tandem_drone_sim tandem_common)
  tandem_hosted(fuzz_make_seeds)
endif()
