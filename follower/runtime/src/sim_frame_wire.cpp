#include "tandem/follower/runtime/sim_frame_wire.hpp"

namespace tandem::follower::runtime {

namespace {
void put(uint8_t* p, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i)
    p[i] = uint8_t(v >> (8 * i));
}
uint64_t get(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v |= uint64_t(p[i]) << (8 * i);
  return v;
}
}  // namespace

void encode_sim_frame_header(const SimFrameHeader& h, uint8_t out[kSimFrameHeaderBytes]) {
  for (size_t i = 0; i < kSimFrameHeaderBytes; ++i)
    out[i] = 0;
  out[0] = 'T', out[1] = 'D', out[2] = 'M', out[3] = 'F';
  put(out + 4, kSimFrameVersion, 2);
  out[6] = uint8_t(h.format);
  put(out + 8, h.width, 2);
  put(out + 10, h.height, 2);
  put(out + 12, h.payload_bytes, 4);
  put(out + 16, h.capture_us, 8);
  put(out + 24, h.sequence, 4);
}

std::string decode_sim_frame_header(const uint8_t in[kSimFrameHeaderBytes], SimFrameHeader* h) {
  if (in[0] != 'T' || in[1] != 'D' || in[2] != 'M' || in[3] != 'F') return "bad magic (not TDMF)";
  if (get(in + 4, 2) != kSimFrameVersion) {
    return "version " + std::to_string(get(in + 4, 2)) + ", this follower reads version " +
           std::to_string(kSimFrameVersion);
  }
  if (in[6] > uint8_t(vision::PixelFormat::Yuyv)) return "unknown format " + std::to_string(in[6]);
  h->format = vision::PixelFormat(in[6]);
  h->width = uint16_t(get(in + 8, 2));
  h->height = uint16_t(get(in + 10, 2));
  h->payload_bytes = uint32_t(get(in + 12, 4));
  h->capture_us = get(in + 16, 8);
  h->sequence = uint32_t(get(in + 24, 4));
  if (h->width == 0 || h->height == 0 || h->width > kSimFrameMaxSide ||
      h->height > kSimFrameMaxSide || (h->width & 1) || (h->height & 1)) {
    return "bad size " + std::to_string(h->width) + "x" + std::to_string(h->height);
  }
  const uint64_t need =
      uint64_t(h->width) * h->height * uint64_t(vision::bytes_per_pixel(h->format));
  if (h->payload_bytes != need) {
    return "payload of " + std::to_string(h->payload_bytes) + " bytes, " + std::to_string(need) +
           " expected";
  }
  return "";
}

}  // namespace tandem::follower::runtime
