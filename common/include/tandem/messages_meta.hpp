// Reflection of the message schema for documentation and tools: every message, field,
// enum and flag with its wire type, unit, scale and range, generated from the same
// X-macro lists as the codecs (messages.hpp). Used on the host only (docs/protocol.md,
// `tandem protocol`, the doc-consistency test), but freestanding like the rest.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "tandem/messages.hpp"

namespace tandem {
namespace meta {

struct FieldMeta {
  const char* name;
  const char* type;  // wire type, e.g. "i16", "u8 enum CommandMode"
  const char* unit;
  double scale;  // physical value = raw * scale (unit above)
  double min;    // raw range times scale
  double max;
  const char* doc;
  uint8_t size;  // bytes on the wire (maximum, for text)
};

struct MessageMeta {
  const char* name;
  uint8_t id;
  const char* doc;
  const FieldMeta* fields;
  uint8_t field_count;
  uint8_t min_size;  // payload bytes
  uint8_t max_size;
};

struct ValueMeta {
  const char* name;
  uint8_t value;  // enum value, or bit number for flags
  const char* doc;
};

struct EnumMeta {
  const char* name;
  const char* doc;
  bool is_flags;
  const char* type;
  const ValueMeta* values;
  uint8_t count;
};

// ---- per-type metadata --------------------------------------------------------------------------
template <typename T>
struct TypeMeta;

#define TANDEM_X_INT_META(T, NAME)                                         \
  template <>                                                              \
  struct TypeMeta<T> {                                                     \
    static const char* type() { return NAME; }                             \
    static const char* unit() { return "1"; }                              \
    static double scale() { return 1.0; }                                  \
    static double min() { return static_cast<double>(IntTraits<T>::min); } \
    static double max() { return static_cast<double>(IntTraits<T>::max); } \
  };
TANDEM_X_INT_META(uint8_t, "u8")
TANDEM_X_INT_META(int8_t, "i8")
TANDEM_X_INT_META(uint16_t, "u16")
TANDEM_X_INT_META(int16_t, "i16")
TANDEM_X_INT_META(uint32_t, "u32")
TANDEM_X_INT_META(int32_t, "i32")
#undef TANDEM_X_INT_META

template <typename Rep, int F, typename U>
struct TypeMeta<Fixed<Rep, F, U>> {
  static const char* type() { return TypeMeta<Rep>::type(); }
  static const char* unit() { return U::symbol(); }
  static double scale() { return 1.0 / static_cast<double>(1LL << F); }
  static double min() { return static_cast<double>(IntTraits<Rep>::min) * scale(); }
  static double max() { return static_cast<double>(IntTraits<Rep>::max) * scale(); }
};

#define TANDEM_X_ENUM_META(Name, doc)                      \
  template <>                                              \
  struct TypeMeta<msg::Name> {                             \
    static const char* type() { return "u8 enum " #Name; } \
    static const char* unit() { return "-"; }              \
    static double scale() { return 1.0; }                  \
    static double min() { return 0; }                      \
    static double max() { return 255; }                    \
  };
TANDEM_ENUMS(TANDEM_X_ENUM_META)
#undef TANDEM_X_ENUM_META

#define TANDEM_X_BITSET_META(Name, RepT, doc)                                 \
  template <>                                                                 \
  struct TypeMeta<msg::Name> {                                                \
    static const char* type() { return "flags " #Name; }                      \
    static const char* unit() { return "-"; }                                 \
    static double scale() { return 1.0; }                                     \
    static double min() { return 0; }                                         \
    static double max() { return static_cast<double>(IntTraits<RepT>::max); } \
  };
TANDEM_BITSETS(TANDEM_X_BITSET_META)
#undef TANDEM_X_BITSET_META

template <>
struct TypeMeta<msg::TextBuf> {
  static const char* type() { return "bytes"; }
  static const char* unit() { return "ASCII"; }
  static double scale() { return 1.0; }
  static double min() { return 0; }
  static double max() { return msg::kTextMax; }
};

// ---- tables -------------------------------------------------------------------------------------
// The field lists name schema types unqualified (NodeId, NavFlags, ...).
using namespace ::tandem::msg;

#define TANDEM_X_FIELD_META(T, fname, fdoc) \
  {#fname,                                  \
   TypeMeta<T>::type(),                     \
   TypeMeta<T>::unit(),                     \
   TypeMeta<T>::scale(),                    \
   TypeMeta<T>::min(),                      \
   TypeMeta<T>::max(),                      \
   fdoc,                                    \
   wire::MaxSize<T>::value},
#define TANDEM_X_MSG_FIELDS(Name, id, doc)                                    \
  inline const FieldMeta* fields_of_##Name() {                                \
    static const FieldMeta f[] = {TANDEM_FIELDS_##Name(TANDEM_X_FIELD_META)}; \
    return f;                                                                 \
  }                                                                           \
  inline uint8_t field_count_of_##Name() {                                    \
    static const FieldMeta f[] = {TANDEM_FIELDS_##Name(TANDEM_X_FIELD_META)}; \
    return static_cast<uint8_t>(sizeof f / sizeof f[0]);                      \
  }
TANDEM_MESSAGES(TANDEM_X_MSG_FIELDS)
#undef TANDEM_X_MSG_FIELDS
#undef TANDEM_X_FIELD_META

inline const MessageMeta* messages(size_t* count) {
#define TANDEM_X_MSG_META(Name, id, doc) \
  {#Name,                                \
   id,                                   \
   doc,                                  \
   fields_of_##Name(),                   \
   field_count_of_##Name(),              \
   msg::MsgTraits<msg::Name>::kMinSize,  \
   msg::MsgTraits<msg::Name>::kMaxSize},
  static const MessageMeta m[] = {TANDEM_MESSAGES(TANDEM_X_MSG_META)};
#undef TANDEM_X_MSG_META
  *count = sizeof m / sizeof m[0];
  return m;
}

inline const EnumMeta* enums(size_t* count) {
#define TANDEM_X_VALUE_META(vname, value, vdoc) {#vname, value, vdoc},
#define TANDEM_X_ENUM_VALUES(Name, doc) \
  static const ValueMeta values_##Name[] = {TANDEM_ENUM_##Name(TANDEM_X_VALUE_META)};
#define TANDEM_X_BITS_VALUES(Name, RepT, doc) \
  static const ValueMeta values_##Name[] = {TANDEM_BITS_##Name(TANDEM_X_VALUE_META)};
  TANDEM_ENUMS(TANDEM_X_ENUM_VALUES)
  TANDEM_BITSETS(TANDEM_X_BITS_VALUES)
#define TANDEM_X_ENUM_META(Name, doc) \
  {#Name, doc,           false,       \
   "u8",  values_##Name, static_cast<uint8_t>(sizeof values_##Name / sizeof values_##Name[0])},
#define TANDEM_X_BITS_META(Name, RepT, doc) \
  {#Name,         doc,                      \
   true,          TypeMeta<RepT>::type(),   \
   values_##Name, static_cast<uint8_t>(sizeof values_##Name / sizeof values_##Name[0])},
  static const EnumMeta e[] = {TANDEM_ENUMS(TANDEM_X_ENUM_META) TANDEM_BITSETS(TANDEM_X_BITS_META)};
#undef TANDEM_X_BITS_META
#undef TANDEM_X_ENUM_META
#undef TANDEM_X_BITS_VALUES
#undef TANDEM_X_ENUM_VALUES
#undef TANDEM_X_VALUE_META
  *count = sizeof e / sizeof e[0];
  return e;
}

}  // namespace meta
}  // namespace tandem
