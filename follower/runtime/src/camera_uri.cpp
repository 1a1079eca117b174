#include "tandem/follower/runtime/camera_uri.hpp"

#include <cstdlib>

#include "tandem/follower/runtime/iidc_source.hpp"
#include "tandem/follower/runtime/replay_source.hpp"
#include "tandem/follower/runtime/sim_source.hpp"
#include "tandem/follower/runtime/v4l2_source.hpp"

namespace tandem::follower::runtime {

namespace {

constexpr const char* kForms =
    "use v4l2:/dev/videoN[@RATE], iidc:[GUID][@RATE], replay:DIR[@RATE] or sim:SOCKET";

[[noreturn]] void bad(const std::string& uri, const std::string& why) {
  throw CameraError("--camera '" + uri + "': " + why + "; " + kForms);
}

// Splits a trailing "@RATE" off `s` (only when RATE is a positive number).
std::optional<double> take_rate(const std::string& uri, std::string* s) {
  const size_t at = s->rfind('@');
  if (at == std::string::npos) return std::nullopt;
  const std::string r = s->substr(at + 1);
  char* end = nullptr;
  const double v = std::strtod(r.c_str(), &end);
  if (r.empty() || *end != '\0' || !(v > 0) || v > 1000)
    bad(uri, "rate '" + r + "' is not in (0, 1000] fps");
  s->resize(at);
  return v;
}

}  // namespace

CameraUri parse_camera_uri(const std::string& uri) {
  const size_t colon = uri.find(':');
  if (colon == std::string::npos) bad(uri, "no scheme");
  const std::string scheme = uri.substr(0, colon);
  std::string rest = uri.substr(colon + 1);
  CameraUri u;
  if (scheme == "v4l2") {
    u.kind = CameraKind::V4l2;
    const size_t q = rest.find("?format=");
    if (q != std::string::npos) {
      vision::PixelFormat f;
      if (!vision::parse_pixel_format(rest.substr(q + 8), &f))
        bad(uri, "unknown format '" + rest.substr(q + 8) + "' (BGGR, GRBG, RGGB, GBRG or YUYV)");
      u.format = f;
      rest.resize(q);
    }
  } else if (scheme == "iidc") {
    u.kind = CameraKind::Iidc;
  } else if (scheme == "replay") {
    u.kind = CameraKind::Replay;
  } else if (scheme == "sim") {
    u.kind = CameraKind::Sim;
  } else {
    bad(uri, "unknown camera type '" + scheme + "'");
  }
  if (u.kind != CameraKind::Sim) u.rate_hz = take_rate(uri, &rest);
  u.target = rest;
  if (u.kind == CameraKind::Iidc && !rest.empty()) {
    char* end = nullptr;
    u.guid = std::strtoull(rest.c_str(), &end, 16);
    if (*end != '\0' || u.guid == 0) bad(uri, "GUID '" + rest + "' is not a hexadecimal number");
  }
  if (u.kind != CameraKind::Iidc && rest.empty()) bad(uri, "no device, directory or path");
  return u;
}

std::unique_ptr<FrameSource> open_camera(const CameraUri& uri, CameraRequest request,
                                         uint64_t now_us) {
  if (uri.rate_hz) request.rate_hz = *uri.rate_hz;
  switch (uri.kind) {
    case CameraKind::V4l2: {
      static SystemV4l2Io io;
      V4l2Options o;
      o.device = uri.target;
      o.format = uri.format;
      return std::make_unique<V4l2Source>(io, o, request);
    }
    case CameraKind::Iidc:
      return std::make_unique<IidcSource>(make_dc1394_api(), uri.guid, request);
    case CameraKind::Replay:
      return std::make_unique<ReplaySource>(uri.target, uri.rate_hz ? *uri.rate_hz : 0, request,
                                            now_us);
    case CameraKind::Sim:
      return std::make_unique<SimSource>(uri.target, request);
  }
  throw CameraError("unknown camera kind");
}

}  // namespace tandem::follower::runtime
