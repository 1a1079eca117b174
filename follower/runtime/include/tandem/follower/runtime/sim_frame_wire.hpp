// The simulation's frame stream (sim:PATH): a renderer process writes frames to the
// follower over a Unix-domain stream socket. Each frame is a 32-byte little-endian
// header followed by its pixel bytes:
//   0  magic "TDMF"           16  capture_us   u64  CLOCK_MONOTONIC µs (0: stamp on arrival)
//   4  version u16 (1)        24  sequence     u32
//   6  format  u8 (PixelFormat: 0 RGGB, 1 GRBG, 2 GBRG, 3 BGGR, 4 YUYV)   7 reserved u8
//   8  width   u16 px         28  reserved     u32 (0)
//  10  height  u16 px
//  12  payload_bytes u32 = width * height * bytes_per_pixel(format)
// Writer: host-tools/sim-frames (SimFrameWriter). Reader: SimSource.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <string>

#include "tandem/vision/pixel_format.hpp"

namespace tandem::follower::runtime {

constexpr size_t kSimFrameHeaderBytes = 32;
constexpr uint16_t kSimFrameVersion = 1;
constexpr int kSimFrameMaxSide = 4096;  // px

struct SimFrameHeader {
  vision::PixelFormat format = vision::PixelFormat::BayerRggb;
  uint16_t width = 0, height = 0;
  uint32_t payload_bytes = 0;
  uint64_t capture_us = 0;
  uint32_t sequence = 0;
};

void encode_sim_frame_header(const SimFrameHeader& h, uint8_t out[kSimFrameHeaderBytes]);
// Empty on success, else why the bytes are not a valid header.
std::string decode_sim_frame_header(const uint8_t in[kSimFrameHeaderBytes], SimFrameHeader* h);

}  // namespace tandem::follower::runtime
