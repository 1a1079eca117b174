#include "tandem/follower/runtime/iidc_source.hpp"

#include <time.h>

#include <cmath>
#include <cstdio>

namespace tandem::follower::runtime {

namespace {
std::string hex_guid(uint64_t guid) {
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(guid));
  return b;
}
uint64_t clock_us(clockid_t id) {
  timespec ts{};
  ::clock_gettime(id, &ts);
  return uint64_t(ts.tv_sec) * 1000000u + uint64_t(ts.tv_nsec) / 1000u;
}
}  // namespace

uint32_t IidcSource::packet_bytes_for(int width, int height, double rate_hz, uint32_t unit) {
  const double per_packet = double(width) * height * rate_hz / 8000.0;
  const uint32_t u = unit ? unit : 1;
  return uint32_t(std::ceil(per_packet / u)) * u;
}

IidcSource::IidcSource(std::unique_ptr<IidcApi> api, uint64_t guid, const CameraRequest& request)
    : api_(std::move(api)), request_(request) {
  name_ = "iidc:" + (guid ? hex_guid(guid) : std::string("(first camera)"));
  if (!api_)
    fail(
        "this follower was built without libdc1394 (the board's static build): install the IIDC "
        "bundle (follower-iidc, docs/follower.md), or on a PC install libdc1394-dev and rebuild");
  const std::vector<uint64_t> guids = api_->cameras();
  if (!api_->last_error().empty()) fail("cannot list cameras (" + api_->last_error() + ")");
  if (guids.empty()) fail("no IIDC camera found; check the cable and permissions (dmesg)");
  bool found = guid == 0;
  std::string listed;
  for (uint64_t g : guids) {
    listed += (listed.empty() ? "" : ", ") + hex_guid(g);
    found = found || g == guid;
  }
  if (!found) fail("no camera with this GUID (found: " + listed + ")");
  if (guid == 0) guid = guids.front();
  std::string model;
  if (!api_->open(guid, &model)) fail("cannot open (" + api_->last_error() + ")");
  name_ = "iidc:" + hex_guid(guid) + " (" + model + ")";
  IidcFormat7Info info;
  if (!api_->format7_info(&info)) fail("has no Format7 mode 0 (" + api_->last_error() + ")");
  if (!info.raw8) fail("Format7 mode 0 offers no RAW8 colour coding; a raw Bayer camera is needed");
  if (!info.bayer) fail("reports no Bayer colour filter for RAW8 (a monochrome sensor?)");
  if (info.max_width < request.width || info.max_height < request.height) {
    fail("Format7 mode 0 is at most " + std::to_string(info.max_width) + "x" +
         std::to_string(info.max_height) + ", " + std::to_string(request.width) + "x" +
         std::to_string(request.height) + " requested");
  }
  format_ = *info.bayer;
  packet_bytes_ =
      packet_bytes_for(request.width, request.height, request.rate_hz, info.packet_unit);
  if (packet_bytes_ > info.packet_max) {
    fail("cannot do " + std::to_string(int(request.rate_hz)) + " fps at " +
         std::to_string(request.width) + "x" + std::to_string(request.height) + " RAW8 (needs " +
         std::to_string(packet_bytes_) + "-byte packets, the camera allows " +
         std::to_string(info.packet_max) + "); ask for less with iidc:GUID@RATE");
  }
  if (!api_->set_format7_raw8(request.width, request.height, packet_bytes_))
    fail("cannot set Format7 RAW8 " + std::to_string(request.width) + "x" +
         std::to_string(request.height) + " (" + api_->last_error() + ")");
  rate_hz_ = request.rate_hz;
  double actual = 0;
  if (api_->set_frame_rate(request.rate_hz, &actual)) {
    rate_hz_ = actual;
    if (std::abs(actual - request.rate_hz) > 0.01 * request.rate_hz) {
      char got[32];
      std::snprintf(got, sizeof got, "%.2f", actual);
      fail("runs at " + std::string(got) + " fps, " + std::to_string(int(request.rate_hz)) +
           " requested (shorten the exposure, or ask for that rate with iidc:GUID@RATE)");
    }
  }
  if (!api_->start(4)) fail("cannot start capture (" + api_->last_error() + ")");
  started_ = true;
}

IidcSource::~IidcSource() {
  if (held_) api_->enqueue();
  if (started_) api_->stop();
}

void IidcSource::fail(const std::string& what) {
  throw CameraError("camera " + name_ + ": " + what);
}

ReadStatus IidcSource::read(uint64_t now_us, CameraFrame* out) {
  if (!error_.empty()) return ReadStatus::Lost;
  if (held_) {
    api_->enqueue();
    held_ = false;
  }
  IidcFrame f;
  switch (api_->dequeue(&f)) {
    case IidcApi::Dequeue::None:
      return ReadStatus::NotYet;
    case IidcApi::Dequeue::Error:
      error_ = "camera " + name_ + ": capture failed (" + api_->last_error() + ")";
      return ReadStatus::Lost;
    case IidcApi::Dequeue::Frame:
      break;
  }
  held_ = true;
  if (f.width != request_.width || f.height != request_.height || !f.data) {
    ++skipped_;
    return ReadStatus::NotYet;
  }
  // libdc1394 stamps frames with the wall clock: move the stamp to the monotonic clock.
  const uint64_t real_now = clock_us(CLOCK_REALTIME);
  const uint64_t age = f.realtime_us && f.realtime_us <= real_now ? real_now - f.realtime_us : 0;
  out->view = {f.data, f.width, f.height, f.stride ? f.stride : f.width, format_};
  out->capture_us = age < now_us ? now_us - age : now_us;
  out->sequence = f.sequence;
  return ReadStatus::Frame;
}

std::string IidcSource::describe() const {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.2f", rate_hz_);
  return "iidc " + name_ + " Format7 RAW8 " + vision::to_string(format_) + " " +
         std::to_string(request_.width) + "x" + std::to_string(request_.height) + " @ " + rate +
         " fps, " + std::to_string(packet_bytes_) + "-byte packets";
}

}  // namespace tandem::follower::runtime
