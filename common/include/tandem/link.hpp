// Message-level send and receive on top of the frame layer: sequence numbering,
// schema validation (known id, exact payload length, defined enum/flag values) and
// per-cause error counters. Used the same way on the AVR, the drones and the host.
#pragma once

#include <stdint.h>

#include "tandem/frame.hpp"
#include "tandem/messages.hpp"

namespace tandem {

struct LinkStats {
  uint16_t unknown_id = 0;   // valid CRC, but no such message in this protocol version
  uint16_t bad_payload = 0;  // wrong length for the id, or a forbidden value
  uint16_t seq_gaps = 0;     // frames missing according to the sender's sequence numbers
};

// Whether `len` is a valid payload length for message `id`.
inline bool valid_payload_length(uint8_t id, uint8_t len) {
  switch (id) {
#define TANDEM_X_LEN(Name, nid, doc) \
  case nid:                          \
    return len >= msg::MsgTraits<msg::Name>::kMinSize && len <= msg::MsgTraits<msg::Name>::kMaxSize;
    TANDEM_MESSAGES(TANDEM_X_LEN)
#undef TANDEM_X_LEN
    default:
      return false;
  }
}

// Numbers outgoing frames and encodes messages into them.
class Sender {
 public:
  // Encodes `m` as one frame into `out`; returns the byte count (0 if `cap` is too small).
  template <typename M>
  uint8_t encode(const M& m, uint8_t* out, uint8_t cap) {
    uint8_t payload[frame::kMaxPayload];
    const uint8_t len = msg::encode_payload(m, payload, sizeof payload);
    if (len == 0 && msg::MsgTraits<M>::kMinSize != 0) return 0;
    const uint8_t n = frame::encode(static_cast<uint8_t>(M::kId), seq_, payload, len, out, cap);
    if (n != 0) seq_ = static_cast<uint8_t>(seq_ + 1);
    return n;
  }
  uint8_t next_seq() const { return seq_; }

 private:
  uint8_t seq_ = 0;
};

// Validates incoming frames against the schema; see push().
class Receiver {
 public:
  // Feeds one byte. Returns true when it completed a frame that carries a known
  // message with a valid payload length; id()/seq()/payload() then describe it.
  bool push(uint8_t byte) {
    if (!decoder_.push(byte)) return false;
    const uint8_t id = decoder_.id();
    if (!msg::is_known(id)) {
      bump(stats_.unknown_id);
      return false;
    }
    if (!valid_payload_length(id, decoder_.payload_len())) {
      bump(stats_.bad_payload);
      return false;
    }
    if (have_seq_ && decoder_.seq() != expected_seq_) {
      const uint8_t gap = static_cast<uint8_t>(decoder_.seq() - expected_seq_);
      // 32-bit sum: on the AVR a 16-bit int would overflow.
      const uint32_t sum = static_cast<uint32_t>(stats_.seq_gaps) + gap;
      stats_.seq_gaps = sum > 0xFFFFu ? static_cast<uint16_t>(0xFFFFu) : static_cast<uint16_t>(sum);
    }
    have_seq_ = true;
    expected_seq_ = static_cast<uint8_t>(decoder_.seq() + 1);
    return true;
  }

  // Feeds one byte and, on a complete valid message, decodes it and calls
  // handler(const Msg&). Returns true when the handler was called.
  template <typename Handler>
  bool push(uint8_t byte, Handler& handler) {
    if (!push(byte)) return false;
    if (!msg::dispatch(decoder_.id(), decoder_.payload(), decoder_.payload_len(), handler)) {
      bump(stats_.bad_payload);
      return false;
    }
    return true;
  }

  // Decodes the current frame as M; false (and counted) if it is not a valid M.
  template <typename M>
  bool decode(M& m) {
    if (decoder_.id() != static_cast<uint8_t>(M::kId)) return false;
    if (!msg::decode_payload(decoder_.payload(), decoder_.payload_len(), m)) {
      bump(stats_.bad_payload);
      return false;
    }
    return true;
  }

  uint8_t id() const { return decoder_.id(); }
  uint8_t seq() const { return decoder_.seq(); }
  const uint8_t* payload() const { return decoder_.payload(); }
  uint8_t payload_len() const { return decoder_.payload_len(); }
  const frame::DecoderStats& frame_stats() const { return decoder_.stats(); }
  const LinkStats& stats() const { return stats_; }
  // Frames rejected for any reason: the Heartbeat's rx_errors.
  uint16_t errors() const {
    const frame::DecoderStats& f = decoder_.stats();
    const uint32_t sum = static_cast<uint32_t>(f.too_long) + f.too_short + f.cobs_error +
                         f.crc_error + stats_.unknown_id + stats_.bad_payload;
    return sum > 0xFFFFu ? static_cast<uint16_t>(0xFFFFu) : static_cast<uint16_t>(sum);
  }

 private:
  static void bump(uint16_t& counter) {
    if (counter != 0xFFFFu) ++counter;
  }
  frame::Decoder decoder_;
  LinkStats stats_;
  bool have_seq_ = false;
  uint8_t expected_seq_ = 0;
};

}  // namespace tandem
