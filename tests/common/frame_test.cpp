// Framing and decoding: round trips, resynchronisation after garbage and kernel text,
// truncation, single-bit errors, and a fixed-seed random stream with no false accepts.
#include <catch2/catch.hpp>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "tandem/crc16.hpp"
#include "tandem/frame.hpp"
#include "tandem/link.hpp"
#include "tandem/messages.hpp"

using namespace tandem;

namespace {
std::vector<uint8_t> make_frame(uint8_t id, uint8_t seq, const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> out(frame::kMaxEncoded);
  const uint8_t n = frame::encode(id, seq, payload.data(), static_cast<uint8_t>(payload.size()),
                                  out.data(), static_cast<uint8_t>(out.size()));
  REQUIRE(n != 0);
  out.resize(n);
  return out;
}
struct Got {
  uint8_t id, seq;
  std::vector<uint8_t> payload;
};
std::vector<Got> feed(frame::Decoder& d, const std::vector<uint8_t>& bytes) {
  std::vector<Got> got;
  for (uint8_t b : bytes) {
    if (d.push(b)) got.push_back({d.id(), d.seq(), {d.payload(), d.payload() + d.payload_len()}});
  }
  return got;
}
}  // namespace

TEST_CASE("CRC-16/CCITT-FALSE check value", "[frame]") {
  const char* s = "123456789";
  CHECK(crc16(reinterpret_cast<const uint8_t*>(s), 9) == 0x29B1);
}

TEST_CASE("every payload length and byte value round-trips", "[frame]") {
  std::mt19937 rng(3);
  frame::Decoder d;
  for (int len = 0; len <= frame::kMaxPayload; ++len) {
    for (int rep = 0; rep < 50; ++rep) {
      std::vector<uint8_t> p(len);
      for (auto& b : p)
        b = static_cast<uint8_t>(rng() % 3 == 0 ? 0 : rng());  // many zeros
      const auto f = make_frame(static_cast<uint8_t>(rng()), static_cast<uint8_t>(rep), p);
      REQUIRE(f.size() == frame::encoded_size(static_cast<uint8_t>(len)));
      REQUIRE(std::count(f.begin() + 1, f.end() - 1, 0) == 0);  // zeros only at the delimiters
      const auto got = feed(d, f);
      REQUIRE(got.size() == 1);
      REQUIRE(got[0].payload == p);
      REQUIRE(got[0].seq == rep);
    }
  }
  uint8_t big[frame::kMaxPayload + 1] = {};
  uint8_t out[frame::kMaxEncoded + 8];
  CHECK(frame::encode(1, 0, big, frame::kMaxPayload + 1, out, sizeof out) == 0);  // too long
  CHECK(frame::encode(1, 0, big, 10, out, 5) == 0);                               // no room
}

TEST_CASE("resynchronises after kernel console text and random garbage", "[frame]") {
  const std::string console =
      "[   12.345678] usb 1-1: new full speed USB device using musb_hdrc and address 2\r\n"
      "Parrot AR.Drone login: ";
  std::vector<uint8_t> stream(console.begin(), console.end());
  const auto f1 = make_frame(2, 7, {1, 2, 3, 0, 5});
  stream.insert(stream.end(), f1.begin(), f1.end());
  // Text interleaved right before a frame with no delimiter of its own.
  const std::string more = "\r\nBusyBox v1.14.0 built-in shell (ash)\r\n";
  stream.insert(stream.end(), more.begin(), more.end());
  std::mt19937 rng(17);
  for (int i = 0; i < 500; ++i)
    stream.push_back(static_cast<uint8_t>(rng()));
  const auto f2 = make_frame(3, 8, {9, 0, 0, 9});
  stream.insert(stream.end(), f2.begin(), f2.end());
  frame::Decoder d;
  const auto got = feed(d, stream);
  REQUIRE(got.size() == 2);
  CHECK(got[0].seq == 7);
  CHECK(got[1].seq == 8);
  CHECK(got[1].payload == std::vector<uint8_t>{9, 0, 0, 9});
  const auto& s = d.stats();
  CHECK(s.frames_ok == 2);
  CHECK(s.too_long + s.too_short + s.cobs_error + s.crc_error >= 1);
}

TEST_CASE("truncated frames are rejected and the next frame still decodes", "[frame]") {
  const auto f = make_frame(2, 1, {10, 20, 30, 40, 50, 60});
  const auto good = make_frame(2, 2, {1});
  frame::Decoder d;
  for (size_t cut = 1; cut < f.size() - 1; ++cut) {
    std::vector<uint8_t> s(f.begin(), f.begin() + static_cast<long>(cut));
    s.push_back(0);  // the link went quiet, then a delimiter
    s.insert(s.end(), good.begin(), good.end());
    const auto got = feed(d, s);
    REQUIRE(got.size() == 1);
    REQUIRE(got[0].seq == 2);
  }
  CHECK(d.stats().crc_error + d.stats().cobs_error + d.stats().too_short > 0);
}

TEST_CASE("every single-bit error is caught", "[frame]") {
  std::mt19937 rng(23);
  frame::Decoder d;
  long flips = 0;
  for (int rep = 0; rep < 80; ++rep) {
    std::vector<uint8_t> p(rng() % (frame::kMaxPayload + 1));
    for (auto& b : p)
      b = static_cast<uint8_t>(rng());
    const auto f = make_frame(static_cast<uint8_t>(rng()), static_cast<uint8_t>(rng()), p);
    for (size_t i = 1; i + 1 < f.size(); ++i) {
      for (int bit = 0; bit < 8; ++bit) {
        auto g = f;
        g[i] ^= static_cast<uint8_t>(1u << bit);
        const auto got = feed(d, g);
        // A flipped bit may become a delimiter and split the frame; nothing may pass.
        REQUIRE(got.empty());
        ++flips;
      }
    }
  }
  INFO(flips << " flipped bits");
  CHECK(flips > 10000);
}

TEST_CASE("10^6 random bytes: no crash, no false accept", "[frame][fuzz]") {
  SECTION("uniform bytes: not even a frame passes the CRC") {
    std::mt19937 rng(0xC0FFEE);
    Receiver rx;
    long accepted = 0;
    for (long i = 0; i < 1000000; ++i)
      accepted += rx.push(static_cast<uint8_t>(rng())) ? 1 : 0;
    CHECK(accepted == 0);
    CHECK(rx.frame_stats().frames_ok == 0);
    CHECK(rx.frame_stats().bytes == 1000000u);
  }
  SECTION("zero-biased bytes: many short candidates, no message accepted") {
    std::mt19937 rng(0xBEEF);
    Receiver rx;
    long accepted = 0;
    for (long i = 0; i < 1000000; ++i) {
      const uint8_t b = (rng() % 16 == 0) ? 0 : static_cast<uint8_t>(rng());
      accepted += rx.push(b) ? 1 : 0;
    }
    const auto& s = rx.frame_stats();
    INFO("crc_error=" << s.crc_error << " too_short=" << s.too_short << " too_long=" << s.too_long
                      << " cobs_error=" << s.cobs_error << " frames_ok=" << s.frames_ok
                      << " unknown_id=" << rx.stats().unknown_id
                      << " bad_payload=" << rx.stats().bad_payload);
    CHECK(accepted == 0);
    CHECK(s.too_long + s.too_short + s.cobs_error + s.crc_error > 50000);
  }
  SECTION("well-formed COBS with random bodies: the CRC-16 residual rate") {
    std::mt19937 rng(0xFACE);
    Receiver rx;
    long accepted = 0, bytes = 0, frames = 0;
    while (bytes < 1000000) {
      // A random body (id, seq, payload, "crc") stuffed correctly, so every candidate
      // reaches the CRC check.
      std::vector<uint8_t> body(4 + rng() % (frame::kMaxPayload + 1));
      for (auto& b : body)
        b = static_cast<uint8_t>(rng() % 8 == 0 ? 0 : rng());
      std::vector<uint8_t> wire{0x00};
      size_t code_at = wire.size();
      wire.push_back(1);
      for (uint8_t b : body) {
        if (b == 0) {
          code_at = wire.size();
          wire.push_back(1);
        } else {
          wire.push_back(b);
          ++wire[code_at];
        }
      }
      wire.push_back(0x00);
      for (uint8_t b : wire)
        accepted += rx.push(b) ? 1 : 0;
      bytes += static_cast<long>(wire.size());
      ++frames;
    }
    const auto& s = rx.frame_stats();
    INFO(frames << " frames, crc_error=" << s.crc_error << " frames_ok=" << s.frames_ok
                << " unknown_id=" << rx.stats().unknown_id
                << " bad_payload=" << rx.stats().bad_payload);
    // Garbage that is valid COBS by chance passes a 16-bit CRC with p = 2^-16 (0.5
    // expected here); the schema checks then reject most of those (docs/protocol.md).
    CHECK(s.cobs_error == 0);
    CHECK(s.crc_error + s.frames_ok == static_cast<uint16_t>(std::min<long>(frames, 65535)));
    CHECK(s.frames_ok <= 4);
    CHECK(accepted <= s.frames_ok);
  }
}

TEST_CASE("receiver counts sequence gaps, unknown ids and bad lengths", "[frame]") {
  Receiver rx;
  Sender tx;
  uint8_t buf[frame::kMaxEncoded];
  msg::Heartbeat hb;
  auto send = [&](const uint8_t* p, uint8_t n) {
    int ok = 0;
    for (uint8_t i = 0; i < n; ++i)
      ok += rx.push(p[i]) ? 1 : 0;
    return ok;
  };
  CHECK(send(buf, tx.encode(hb, buf, sizeof buf)) == 1);
  tx.encode(hb, buf, sizeof buf);  // lost on the way
  tx.encode(hb, buf, sizeof buf);  // lost on the way
  CHECK(send(buf, tx.encode(hb, buf, sizeof buf)) == 1);
  CHECK(rx.stats().seq_gaps == 2);
  const auto unknown = make_frame(200, 4, {1, 2});
  CHECK(send(unknown.data(), static_cast<uint8_t>(unknown.size())) == 0);
  CHECK(rx.stats().unknown_id == 1);
  const auto short_nav = make_frame(static_cast<uint8_t>(msg::MsgId::NavState), 5, {1, 2, 3});
  CHECK(send(short_nav.data(), static_cast<uint8_t>(short_nav.size())) == 0);
  CHECK(rx.stats().bad_payload == 1);
  // A Command whose mode is not defined: right length, forbidden value.
  std::vector<uint8_t> bad_mode(msg::MsgTraits<msg::Command>::kMinSize, 0);
  bad_mode[0] = 99;
  const auto bad = make_frame(static_cast<uint8_t>(msg::MsgId::Command), 6, bad_mode);
  struct Sink {
    int n = 0;
    void operator()(const msg::Command&) { ++n; }
    void operator()(...) {}
  } sink;
  for (uint8_t b : bad)
    rx.push(b, sink);
  CHECK(sink.n == 0);
  CHECK(rx.stats().bad_payload == 2);
  CHECK(rx.errors() >= 3);
}
