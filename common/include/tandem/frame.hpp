// Byte-stream framing for the serial links (115200 8N1 between the drone proxy and the
// leader MCU or the follower computer).
//
// On the wire a frame is   0x00  COBS( id | seq | payload | crc16_le )  0x00
//   id      message id (msg::MsgId)
//   seq     sender's frame counter, +1 per frame, wraps at 256
//   payload 0..kMaxPayload bytes
//   crc16   CRC-16/CCITT-FALSE over id, seq and payload, little-endian
// COBS removes every 0x00 from the frame body, so 0x00 only ever delimits frames:
// after any garbage (the AR.Drone debug port carries kernel console text) the decoder
// is back in sync at the next delimiter, and the leading delimiter ends whatever text
// came before a frame. Why COBS rather than sync byte + length: see docs/protocol.md.
#pragma once

#include <stdint.h>

namespace tandem {
namespace frame {

constexpr uint8_t kMaxPayload = 48;
constexpr uint8_t kHeaderSize = 2;  // id, seq
constexpr uint8_t kCrcSize = 2;
constexpr uint8_t kMaxBody = kHeaderSize + kMaxPayload + kCrcSize;
// Two delimiters, one COBS code byte (bodies are shorter than 254 bytes), the body.
constexpr uint8_t kMaxEncoded = 2 + 1 + kMaxBody;
static_assert(kMaxBody < 254, "one COBS block per frame keeps the overhead fixed");

// Bytes on the wire for a payload of `payload_len` bytes.
constexpr uint8_t encoded_size(uint8_t payload_len) {
  return static_cast<uint8_t>(2 + 1 + kHeaderSize + payload_len + kCrcSize);
}

// Writes one complete frame (both delimiters included) into `out`. Returns the number
// of bytes written, or 0 if the payload is too long or `cap` too small.
uint8_t encode(uint8_t id, uint8_t seq, const uint8_t* payload, uint8_t len, uint8_t* out,
               uint8_t cap);

// Error counters by cause. They saturate at 65535 rather than wrap.
struct DecoderStats {
  uint16_t frames_ok = 0;
  uint16_t too_long = 0;    // more than kMaxBody bytes before a delimiter (incl. text)
  uint16_t too_short = 0;   // body shorter than id + seq + crc
  uint16_t cobs_error = 0;  // delimiter inside a COBS block (truncated frame)
  uint16_t crc_error = 0;   // CRC mismatch
  uint32_t bytes = 0;       // every byte fed in, wraps
};

// Incremental decoder: feed it one byte at a time from any stream. It never reads or
// writes outside its own buffer, whatever the input.
class Decoder {
 public:
  // Returns true when `byte` completed a frame with a valid CRC; the frame is then
  // available through id()/seq()/payload()/payload_len() until the next push().
  bool push(uint8_t byte);

  uint8_t id() const { return buf_[0]; }
  uint8_t seq() const { return buf_[1]; }
  const uint8_t* payload() const { return buf_ + kHeaderSize; }
  uint8_t payload_len() const { return static_cast<uint8_t>(len_ - kHeaderSize - kCrcSize); }
  const DecoderStats& stats() const { return stats_; }
  void reset();

 private:
  bool finish();
  static void bump(uint16_t& counter) {
    if (counter != 0xFFFFu) ++counter;
  }

  uint8_t buf_[kMaxBody] = {};
  uint8_t len_ = 0;         // decoded bytes in buf_
  uint8_t block_left_ = 0;  // data bytes still to come in the current COBS block
  uint8_t block_code_ = 0;  // code byte of the current block (0: expecting a code byte)
  bool started_ = false;    // any byte since the last delimiter
  bool discard_ = false;    // frame already known bad: skip to the next delimiter
  bool complete_ = false;   // buf_ holds a valid frame
  DecoderStats stats_;
};

}  // namespace frame
}  // namespace tandem
