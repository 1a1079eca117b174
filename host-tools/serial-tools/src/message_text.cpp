#include "tandem/serial/message_text.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "tandem/frame.hpp"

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
  for (uint8_t i = 0; i < t.len; ++i)
    o << (t.chars[i] >= 32 && t.chars[i] < 127 ? t.chars[i] : '?');
}

// What kind of value a field holds, and its unit text ("" for none).
template <typename T>
FieldKind kind_of(const T&) {
  return std::is_integral<T>::value ? FieldKind::Number : FieldKind::Word;
}
template <typename Rep, int F, typename U>
FieldKind kind_of(const Fixed<Rep, F, U>&) {
  return FieldKind::Number;
}
FieldKind kind_of(const TextBuf&) {
  return FieldKind::Text;
}
template <typename T>
std::string unit_of(const T&) {
  return "";
}
template <typename Rep, int F, typename U>
std::string unit_of(const Fixed<Rep, F, U>&) {
  const std::string sym = U::symbol();
  return sym == "1" || sym == "fraction of max" ? "" : sym;
}

struct Collector {
  MessageFields* out;
  template <typename T>
  void add(const char* name, const T& v) {
    std::ostringstream o;
    put(o, v);
    out->fields.push_back({name, o.str(), unit_of(v), kind_of(v)});
  }
#define TANDEM_X_FIELD_ADD(T, name, doc) add(#name, m.name);
#define TANDEM_X_MSG_ADD(Name, id, doc)      \
  void operator()(const Name& m) {           \
    out->name = #Name;                       \
    TANDEM_FIELDS_##Name(TANDEM_X_FIELD_ADD) \
  }
  TANDEM_MESSAGES(TANDEM_X_MSG_ADD)
#undef TANDEM_X_MSG_ADD
#undef TANDEM_X_FIELD_ADD
};
}  // namespace

bool message_fields(uint8_t id, const uint8_t* payload, uint8_t len, MessageFields* out) {
  *out = MessageFields{};
  Collector c{out};
  return msg::dispatch(id, payload, len, c);
}

bool message_id(const std::string& name, uint8_t* id) {
#define TANDEM_X_MSG_FIND(Name, nid, doc) \
  if (name == #Name) {                    \
    *id = nid;                            \
    return true;                          \
  }
  TANDEM_MESSAGES(TANDEM_X_MSG_FIND)
#undef TANDEM_X_MSG_FIND
  return false;
}

std::string message_names() {
#define TANDEM_X_MSG_NAME(Name, nid, doc) ", " #Name
  return std::string(TANDEM_MESSAGES(TANDEM_X_MSG_NAME)).substr(2);
#undef TANDEM_X_MSG_NAME
}

std::vector<std::string> field_names(uint8_t id) {
  uint8_t payload[frame::kMaxPayload];
  uint8_t len = 0;
  switch (id) {
#define TANDEM_X_MSG_DEFAULT(Name, nid, doc)               \
  case nid:                                                \
    len = encode_payload(Name{}, payload, sizeof payload); \
    break;
    TANDEM_MESSAGES(TANDEM_X_MSG_DEFAULT)
#undef TANDEM_X_MSG_DEFAULT
    default:
      return {};
  }
  MessageFields m;
  std::vector<std::string> names;
  if (message_fields(id, payload, len, &m))
    for (const FieldText& f : m.fields)
      names.push_back(f.name);
  return names;
}

std::string message_text(uint8_t id, const uint8_t* payload, uint8_t len) {
  MessageFields m;
  if (!message_fields(id, payload, len, &m)) return "? id=" + std::to_string(id);
  std::string s = m.name;
  for (const FieldText& f : m.fields) {
    const bool quote = f.kind == FieldKind::Text;
    s += " " + f.name + "=" + (quote ? "\"" : "") + f.value + (quote ? "\"" : "") + f.unit;
  }
  return s;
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
