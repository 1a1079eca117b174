# The `tandem` host CLI. Verbs: one verb_<name>.cpp each (see verbs.hpp).
add_executable(tandem
  main.cpp
  verb_protocol.cpp
  verb_avr_run.cpp
  verb_render.cpp
  verb_detect.cpp
  verb_calibrate_color.cpp
  frame_inputs.cpp
)
target_link_libraries(tandem PRIVATE CLI11::CLI11 tandem_protocol_tools tandem_avrsim
                                     tandem_render tandem_imageio tandem_vision)
tandem_hosted(tandem)
