// One-line text form of any protocol message ("NavState drone_time_us=12.5 s ..."), and
// its fields one by one (for --json/--csv), from the schema's X-macro lists; Command
// construction for `tandem send`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tandem/messages.hpp"

namespace tandem::serial {

enum class FieldKind { Number, Word, Text };  // Word: an enum or flag names
struct FieldText {
  std::string name, value, unit;  // value without its unit ("812", "Hovering", "Flying|...")
  FieldKind kind;
};
struct MessageFields {
  std::string name;  // "NavState"
  std::vector<FieldText> fields;
};
// Every field of the message in schema order; false for an undecodable payload.
bool message_fields(uint8_t id, const uint8_t* payload, uint8_t len, MessageFields* out);

// The id of the message called `name` ("NavState"); false if there is none.
bool message_id(const std::string& name, uint8_t* id);
// "Heartbeat, NavState, ...": every message name, in schema order.
std::string message_names();
// The field names of message `id`, in schema order (empty for an unknown id).
std::vector<std::string> field_names(uint8_t id);

// "Name field=value ..." with units; "?" for an undecodable payload.
std::string message_text(uint8_t id, const uint8_t* payload, uint8_t len);

// Builds the Command for an action name of `tandem send` (takeoff, land, hover,
// emergency, reset-emergency, ftrim, move). Fractions must be in [-1, 1]; throws
// std::invalid_argument otherwise or for an unknown action.
msg::Command make_command(const std::string& action, double roll, double pitch, double gaz,
                          double yaw);

}  // namespace tandem::serial
