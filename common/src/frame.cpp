// COBS framing with CRC-16; see frame.hpp for the wire format.
#include "tandem/frame.hpp"

#include "tandem/crc16.hpp"

namespace tandem {
namespace frame {

uint8_t encode(uint8_t id, uint8_t seq, const uint8_t* payload, uint8_t len, uint8_t* out,
               uint8_t cap) {
  if (len > kMaxPayload || cap < encoded_size(len)) return 0;
  // Body = id, seq, payload, crc (little-endian); COBS-encode it on the fly.
  const uint8_t header[kHeaderSize] = {id, seq};
  const uint16_t crc = crc16(payload, len, crc16(header, kHeaderSize));
  const uint8_t body_len = static_cast<uint8_t>(kHeaderSize + len + kCrcSize);

  uint8_t n = 0;
  out[n++] = 0x00;  // leading delimiter: ends any text that came before
  uint8_t code_pos = n++;
  uint8_t code = 1;
  for (uint8_t i = 0; i < body_len; ++i) {
    const uint8_t b = i == 0                   ? id
                      : i == 1                 ? seq
                      : i < kHeaderSize + len  ? payload[i - kHeaderSize]
                      : i == kHeaderSize + len ? static_cast<uint8_t>(crc & 0xFFu)
                                               : static_cast<uint8_t>(crc >> 8);
    if (b == 0x00) {
      out[code_pos] = code;
      code_pos = n++;
      code = 1;
    } else {
      out[n++] = b;
      ++code;
    }
  }
  out[code_pos] = code;
  out[n++] = 0x00;  // trailing delimiter
  return n;
}

void Decoder::reset() {
  len_ = 0;
  block_left_ = 0;
  block_code_ = 0;
  started_ = false;
  discard_ = false;
  complete_ = false;
}

bool Decoder::push(uint8_t byte) {
  ++stats_.bytes;
  if (complete_) {
    // The previous frame has been consumed; start afresh.
    complete_ = false;
    len_ = 0;
  }
  if (byte == 0x00) {
    const bool ok = started_ && !discard_ && finish();
    len_ = ok ? len_ : 0;
    block_left_ = 0;
    block_code_ = 0;
    started_ = false;
    discard_ = false;
    complete_ = ok;
    return ok;
  }
  started_ = true;
  if (discard_) return false;
  if (block_left_ == 0) {
    // A code byte. Except for the first block, the previous block (if shorter than
    // 254 data bytes) ended with an implied zero.
    if (block_code_ != 0 && block_code_ != 0xFF) {
      if (len_ >= kMaxBody) {
        bump(stats_.too_long);
        discard_ = true;
        return false;
      }
      buf_[len_++] = 0x00;
    }
    block_code_ = byte;
    block_left_ = static_cast<uint8_t>(byte - 1);
    return false;
  }
  if (len_ >= kMaxBody) {
    bump(stats_.too_long);
    discard_ = true;
    return false;
  }
  buf_[len_++] = byte;
  --block_left_;
  return false;
}

bool Decoder::finish() {
  if (block_left_ != 0) {
    bump(stats_.cobs_error);
    return false;
  }
  if (len_ < kHeaderSize + kCrcSize) {
    bump(stats_.too_short);
    return false;
  }
  const uint8_t data_len = static_cast<uint8_t>(len_ - kCrcSize);
  // `unsigned` so the shift is defined where int is 16 bits.
  const uint16_t got =
      static_cast<uint16_t>(buf_[data_len] | (static_cast<unsigned>(buf_[data_len + 1]) << 8));
  if (crc16(buf_, data_len) != got) {
    bump(stats_.crc_error);
    return false;
  }
  bump(stats_.frames_ok);
  return true;
}

}  // namespace frame
}  // namespace tandem
