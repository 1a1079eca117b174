// Every message round-trips through encode -> frame -> decode with random valid values;
// invalid values are rejected; the link budget holds with the real encoded sizes.
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "tandem/link.hpp"
#include "tandem/messages.hpp"

using namespace tandem;

namespace {
using Rng = std::mt19937;

template <typename T>
void randomize(T& v, Rng& rng) {
  v = static_cast<T>(rng());
}
template <typename R, int F, typename U>
void randomize(Fixed<R, F, U>& v, Rng& rng) {
  v = Fixed<R, F, U>::from_raw(static_cast<R>(rng()));
}
// Enums: a random defined value.
#define TANDEM_X_RANDOM_ENUM(Name, doc)       \
  void randomize(msg::Name& v, Rng& rng) {    \
    do {                                      \
      v = static_cast<msg::Name>(rng() % 16); \
    } while (!msg::is_valid(v));              \
  }
TANDEM_ENUMS(TANDEM_X_RANDOM_ENUM)
#undef TANDEM_X_RANDOM_ENUM
void randomize(msg::NavFlags& v, Rng& rng) {
  v.bits = static_cast<uint16_t>(rng() & msg::NavFlags::kDefined);
}
void randomize(msg::TextBuf& v, Rng& rng) {
  v.len = static_cast<uint8_t>(rng() % (msg::kTextMax + 1));
  for (uint8_t i = 0; i < v.len; ++i)
    v.chars[i] = static_cast<char>(' ' + rng() % 95);
}

template <typename T>
bool same(const T& a, const T& b) {
  return a == b;
}
bool same(const msg::TextBuf& a, const msg::TextBuf& b) {
  return a.len == b.len && std::equal(a.chars, a.chars + a.len, b.chars);
}

#define TANDEM_X_RAND_FIELD(T, name, doc) randomize(m.name, rng);
#define TANDEM_X_SAME_FIELD(T, name, doc) ok = ok && same(a.name, b.name);
#define TANDEM_X_HELPERS(Name, id, doc)                  \
  void randomize(msg::Name& m, Rng& rng) {               \
    TANDEM_FIELDS_##Name(TANDEM_X_RAND_FIELD)            \
  }                                                      \
  bool same(const msg::Name& a, const msg::Name& b) {    \
    bool ok = true;                                      \
    TANDEM_FIELDS_##Name(TANDEM_X_SAME_FIELD) return ok; \
  }
TANDEM_MESSAGES(TANDEM_X_HELPERS)
#undef TANDEM_X_HELPERS

template <typename M>
void round_trip(Rng& rng, Sender& tx, Receiver& rx) {
  for (int i = 0; i < 2000; ++i) {
    M m;
    randomize(m, rng);
    uint8_t buf[frame::kMaxEncoded];
    const uint8_t n = tx.encode(m, buf, sizeof buf);
    REQUIRE(n != 0);
    REQUIRE(n <= frame::encoded_size(msg::MsgTraits<M>::kMaxSize));
    int got = 0;
    for (uint8_t k = 0; k < n; ++k) {
      if (rx.push(buf[k])) {
        M back;
        REQUIRE(rx.decode(back));
        REQUIRE(same(m, back));
        ++got;
      }
    }
    REQUIRE(got == 1);
  }
}
}  // namespace

TEST_CASE("every message round-trips with random valid values", "[messages]") {
  Rng rng(2024);
  Sender tx;
  Receiver rx;
#define TANDEM_X_ROUND_TRIP(Name, id, doc) \
  SECTION(#Name) {                         \
    round_trip<msg::Name>(rng, tx, rx);    \
  }
  TANDEM_MESSAGES(TANDEM_X_ROUND_TRIP)
#undef TANDEM_X_ROUND_TRIP
  CHECK(rx.stats().seq_gaps == 0);
  CHECK(rx.errors() == 0);
}

TEST_CASE("NavState has the documented little-endian layout", "[messages]") {
  msg::NavState n;
  n.drone_time_us = Microseconds32::from_raw(0x04030201u);
  n.navdata_seq = 0x0605;
  n.flags.bits = msg::NavFlags::kFlying | msg::NavFlags::kLowBattery;
  n.ctrl_state = msg::CtrlState::Hovering;
  n.ctrl_minor = 7;
  n.battery_pct = Percent8::from_raw(55);
  n.roll_mrad = Milliradians16::from_raw(-2);
  n.yaw_mrad = Milliradians16::from_raw(0x1234);
  n.vz_mm_s = MmPerS16::from_raw(-300);
  uint8_t p[64];
  const uint8_t len = msg::encode_payload(n, p, sizeof p);
  REQUIRE(len == 25);
  const std::vector<uint8_t> got(p, p + len);
  const std::vector<uint8_t> want = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x05, 0x00, 4,
                                     7,    55,   0xFE, 0xFF, 0x00, 0x00, 0x34, 0x12, 0x00,
                                     0x00, 0x00, 0x00, 0x00, 0x00, 0xD4, 0xFE};
  CHECK(got == want);
}

TEST_CASE("forbidden values are rejected", "[messages]") {
  msg::NavState n;
  uint8_t p[64];
  const uint8_t len = msg::encode_payload(n, p, sizeof p);
  p[6] = 0x00;
  p[7] = 0x80;  // an undefined flag bit
  CHECK_FALSE(msg::decode_payload(p, len, n));
  p[7] = 0x00;
  p[8] = 10;  // CtrlState 10 does not exist
  CHECK_FALSE(msg::decode_payload(p, len, n));
  p[8] = 2;
  CHECK(msg::decode_payload(p, len, n));
  CHECK_FALSE(msg::decode_payload(p, len - 1, n));  // exact length
  msg::Text t;
  uint8_t long_text[msg::kTextMax + 2] = {1};
  CHECK_FALSE(msg::decode_payload(long_text, sizeof long_text, t));
  CHECK(msg::decode_payload(long_text, 1, t));  // empty line
}

TEST_CASE("the largest message fits a frame", "[messages]") {
  CHECK(msg::max_payload_size() <= frame::kMaxPayload);
  CHECK(msg::MsgTraits<msg::NavState>::kMaxSize == 25);
  CHECK(msg::MsgTraits<msg::Command>::kMaxSize == 9);
}
