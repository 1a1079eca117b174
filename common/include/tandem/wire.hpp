// Explicit little-endian encoding of message fields. Every field type has a WireTraits
// specialisation giving its size and how to put/get it byte by byte; nothing is ever
// memcpy'd, so struct layout, padding and host byte order never reach the wire.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "tandem/fixed.hpp"
#include "tandem/int_traits.hpp"

namespace tandem {
namespace wire {

// Bounded cursor over an output buffer. Writing past the end is a no-op that marks
// the writer as failed (it never writes out of bounds).
class Writer {
 public:
  Writer(uint8_t* buf, uint8_t cap) : buf_(buf), cap_(cap), len_(0), ok_(true) {}
  void byte(uint8_t b) {
    if (len_ >= cap_) {
      ok_ = false;
      return;
    }
    buf_[len_++] = b;
  }
  uint8_t size() const { return len_; }
  bool ok() const { return ok_; }

 private:
  uint8_t* buf_;
  uint8_t cap_;
  uint8_t len_;
  bool ok_;
};

// Bounded cursor over an input buffer. Reading past the end yields 0 and marks the
// reader as failed.
class Reader {
 public:
  Reader(const uint8_t* buf, uint8_t len) : buf_(buf), len_(len), pos_(0), ok_(true) {}
  uint8_t byte() {
    if (pos_ >= len_) {
      ok_ = false;
      return 0;
    }
    return buf_[pos_++];
  }
  uint8_t remaining() const { return static_cast<uint8_t>(len_ - pos_); }
  bool ok() const { return ok_; }
  void fail() { ok_ = false; }

 private:
  const uint8_t* buf_;
  uint8_t len_;
  uint8_t pos_;
  bool ok_;
};

// Unsigned integers, least significant byte first.
template <typename U>
inline void put_le(Writer& w, U v) {
  for (int i = 0; i < IntTraits<U>::bits / 8; ++i) {
    w.byte(static_cast<uint8_t>(v & 0xFFu));
    v = static_cast<U>(v >> 8);
  }
}
template <typename U>
inline U get_le(Reader& r) {
  U v = 0;
  for (int i = 0; i < IntTraits<U>::bits / 8; ++i) {
    // Shift in 32 bits: a uint16_t would promote to the AVR's 16-bit signed int.
    v = static_cast<U>(v | static_cast<U>(static_cast<uint32_t>(r.byte()) << (8 * i)));
  }
  return v;
}

// Two's complement bit pattern of a signed value, computed without relying on
// implementation-defined conversions.
template <typename S, typename U>
constexpr U to_twos(S v) {
  return v < 0 ? static_cast<U>(static_cast<U>(0) - static_cast<U>(-(v + 1)) - 1u)
               : static_cast<U>(v);
}
template <typename S, typename U>
constexpr S from_twos(U u) {
  return u > static_cast<U>(IntTraits<S>::max)
             ? static_cast<S>(-static_cast<S>(static_cast<U>(~u)) - 1)
             : static_cast<S>(u);
}

template <typename T>
struct UnsignedOf;
template <>
struct UnsignedOf<int8_t> {
  using type = uint8_t;
};
template <>
struct UnsignedOf<int16_t> {
  using type = uint16_t;
};
template <>
struct UnsignedOf<int32_t> {
  using type = uint32_t;
};
template <>
struct UnsignedOf<uint8_t> {
  using type = uint8_t;
};
template <>
struct UnsignedOf<uint16_t> {
  using type = uint16_t;
};
template <>
struct UnsignedOf<uint32_t> {
  using type = uint32_t;
};

// Any fixed-width integer.
template <typename I>
inline void put_int(Writer& w, I v) {
  using U = typename UnsignedOf<I>::type;
  put_le<U>(w, IntTraits<I>::is_signed ? to_twos<I, U>(v) : static_cast<U>(v));
}
template <typename I>
inline I get_int(Reader& r) {
  using U = typename UnsignedOf<I>::type;
  const U u = get_le<U>(r);
  return IntTraits<I>::is_signed ? from_twos<I, U>(u) : static_cast<I>(u);
}

// WireTraits<T>: kSize, put(), get() (get returns false for values the schema forbids,
// e.g. an enum value that is not defined). Specialised for integers, Fixed, and by the
// schema for enums, bit sets and text.
template <typename T, typename Enable = void>
struct WireTraits;

#define TANDEM_WIRE_INT(T)                                \
  template <>                                             \
  struct WireTraits<T> {                                  \
    static constexpr uint8_t kSize = sizeof(T);           \
    static void put(Writer& w, T v) { put_int<T>(w, v); } \
    static bool get(Reader& r, T& v) {                    \
      v = get_int<T>(r);                                  \
      return true;                                        \
    }                                                     \
  };
TANDEM_WIRE_INT(uint8_t)
TANDEM_WIRE_INT(int8_t)
TANDEM_WIRE_INT(uint16_t)
TANDEM_WIRE_INT(int16_t)
TANDEM_WIRE_INT(uint32_t)
TANDEM_WIRE_INT(int32_t)
#undef TANDEM_WIRE_INT

template <typename Rep, int F, typename U>
struct WireTraits<Fixed<Rep, F, U>> {
  static constexpr uint8_t kSize = sizeof(Rep);
  static void put(Writer& w, Fixed<Rep, F, U> v) { put_int<Rep>(w, v.raw()); }
  static bool get(Reader& r, Fixed<Rep, F, U>& v) {
    v = Fixed<Rep, F, U>::from_raw(get_int<Rep>(r));
    return true;
  }
};

template <typename T>
inline void put(Writer& w, const T& v) {
  WireTraits<T>::put(w, v);
}
template <typename T>
inline bool get(Reader& r, T& v) {
  return WireTraits<T>::get(r, v);
}

}  // namespace wire
}  // namespace tandem
