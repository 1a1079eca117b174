// --camera URIs of the follower program:
//   v4l2:DEVICE[@RATE][?format=BGGR|GRBG|RGGB|GBRG|YUYV]   e.g. v4l2:/dev/video0
//   iidc:[GUID][@RATE]        GUID in hex (empty: the first camera), e.g. iidc:00b09d0100a1b2c3
//   replay:DIR[@RATE]         no RATE: as fast as possible
//   sim:SOCKET_PATH           frames from a renderer process (sim_frame_wire.hpp)
// RATE is frames per second (default 60 for cameras).
#pragma once

#include <stdint.h>

#include <memory>
#include <optional>
#include <string>

#include "tandem/follower/runtime/frame_source.hpp"

namespace tandem::follower::runtime {

enum class CameraKind : uint8_t { V4l2, Iidc, Replay, Sim };

struct CameraUri {
  CameraKind kind = CameraKind::Replay;
  std::string target;                         // device, GUID text, directory or socket path
  std::optional<double> rate_hz;              // from @RATE
  std::optional<vision::PixelFormat> format;  // v4l2 ?format=
  uint64_t guid = 0;                          // iidc
};

// Throws CameraError with a one-line message naming the URI and the accepted forms.
CameraUri parse_camera_uri(const std::string& uri);

// Opens the camera (real devices, replay, or the simulation socket); throws CameraError.
std::unique_ptr<FrameSource> open_camera(const CameraUri& uri, CameraRequest request,
                                         uint64_t now_us);

}  // namespace tandem::follower::runtime
