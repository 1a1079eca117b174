// One-line text form of any protocol message ("NavState drone_time_us=12.5 s ..."), from
// the schema's X-macro lists, and Command construction for `tandem send`.
#pragma once

#include <cstdint>
#include <string>

#include "tandem/messages.hpp"

namespace tandem::serial {

// "Name field=value ..." with units; "?" for an undecodable payload.
std::string message_text(uint8_t id, const uint8_t* payload, uint8_t len);

// Builds the Command for an action name of `tandem send` (takeoff, land, hover,
// emergency, reset-emergency, ftrim, move). Fractions must be in [-1, 1]; throws
// std::invalid_argument otherwise or for an unknown action.
msg::Command make_command(const std::string& action, double roll, double pitch, double gaz,
                          double yaw);

}  // namespace tandem::serial
