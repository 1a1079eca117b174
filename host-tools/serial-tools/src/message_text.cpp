#include "tandem/serial/message_text.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tandem::serial {

namespace {
using namespace ::tandem::msg;

[[maybe_unused]] void put(std::ostream& o, uint8_t v) {
  o << static_cast<unsigned>(v);
}
[[maybe_unused]] void put(std::ostream& o, int8_t v) {
  o << static_cast<int>(v);
}
[[maybe_unused]] void put(std::ostream& o, uint16_t v) {
  o << v;
}
[[maybe_unused]] void put(std::ostream& o, int16_t v) {
  o << v;
}
[[maybe_unused]] void put(std::ostream& o, uint32_t v) {
  o << v;
}
[[maybe_unused]] void put(std::ostream& o, int32_t v) {
  o << v;
}
template <typename Rep, int F, typename U>
void put(std::ostream& o, Fixed<Rep, F, U> v) {
  if (F == 0) {
    o << static_cast<long long>(v.raw());
  } else {
    o << v.to_double();
  }
  const std::string sym = U::symbol();
  if (!sym.empty() && sym != "1" && sym != "fraction of max") o << sym;
}
#define TANDEM_X_ENUM_NAME(name, value, doc) \
  case value:                                \
    o << #name;                              \
    return;
#define TANDEM_X_ENUM_PUT(Name, doc)                                            \
  void put(std::ostream& o, Name v) {                                           \
    switch (static_cast<uint8_t>(v)) { TANDEM_ENUM_##Name(TANDEM_X_ENUM_NAME) } \
    o << static_cast<unsigned>(v);                                              \
  }
TANDEM_ENUMS(TANDEM_X_ENUM_PUT)
#undef TANDEM_X_ENUM_PUT
#undef TANDEM_X_ENUM_NAME
#define TANDEM_X_BIT_NAME(name, bit, doc) \
  if (v.bits >> bit & 1u) {               \
    o << (first ? "" : "|") << #name;     \
    first = false;                        \
  }
#define TANDEM_X_BITS_PUT(Name, RepT, doc)                     \
  void put(std::ostream& o, Name v) {                          \
    bool first = true;                                         \
    TANDEM_BITS_##Name(TANDEM_X_BIT_NAME) if (first) o << "-"; \
  }
TANDEM_BITSETS(TANDEM_X_BITS_PUT)
#undef TANDEM_X_BITS_PUT
#undef TANDEM_X_BIT_NAME
void put(std::ostream& o, const TextBuf& t) {
  o << '"';
  for (uint8_t i = 0; i < t.len; ++i)
    o << (t.chars[i] >= 32 && t.chars[i] < 127 ? t.chars[i] : '?');
  o << '"';
}

struct Printer {
  std::ostringstream o;
#define TANDEM_X_FIELD_PUT(T, name, doc) \
  o << " " #name "=";                    \
  put(o, m.name);
#define TANDEM_X_MSG_PUT(Name, id, doc)      \
  void operator()(const Name& m) {           \
    o << #Name;                              \
    TANDEM_FIELDS_##Name(TANDEM_X_FIELD_PUT) \
  }
  TANDEM_MESSAGES(TANDEM_X_MSG_PUT)
#undef TANDEM_X_MSG_PUT
#undef TANDEM_X_FIELD_PUT
};
}  // namespace

std::string message_text(uint8_t id, const uint8_t* payload, uint8_t len) {
  Printer p;
  if (!msg::dispatch(id, payload, len, p)) return "? id=" + std::to_string(id);
  return p.o.str();
}

msg::Command make_command(const std::string& action, double roll, double pitch, double gaz,
                          double yaw) {
  msg::Command c;
  if (action == "takeoff")
    c.mode = CommandMode::TakeOff;
  else if (action == "land")
    c.mode = CommandMode::Land;
  else if (action == "hover")
    c.mode = CommandMode::Hover;
  else if (action == "emergency")
    c.mode = CommandMode::Emergency;
  else if (action == "reset-emergency")
    c.mode = CommandMode::ResetEmergency;
  else if (action == "ftrim")
    c.mode = CommandMode::FlatTrim;
  else if (action == "move")
    c.mode = CommandMode::Move;
  else
    throw std::invalid_argument("unknown action '" + action + "'");
  for (double v : {roll, pitch, gaz, yaw})
    if (!std::isfinite(v) || v < -1 || v > 1)
      throw std::invalid_argument("move values are fractions in [-1, 1]");
  if (c.mode == CommandMode::Move) {
    c.roll = CmdFraction::from_double(roll);
    c.pitch = CmdFraction::from_double(pitch);
    c.gaz = CmdFraction::from_double(gaz);
    c.yaw_rate = CmdFraction::from_double(yaw);
  }
  return c;
}

}  // namespace tandem::serial
