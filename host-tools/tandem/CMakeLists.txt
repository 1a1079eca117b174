# The `tandem` host CLI. Verbs: one verb_<name>.cpp each (see verbs.hpp).
add_executable(tandem
  main.cpp
  verb_protocol.cpp
  verb_avr_run.cpp
  verb_flash.cpp
  verb_param.cpp
)
target_link_libraries(tandem PRIVATE CLI11::CLI11 tandem_protocol_tools tandem_avrsim tandem_flash tandem_leader_tools)
tandem_hosted(tandem)
