// IIDC (FireWire / USB industrial cameras such as the Point Grey Firefly MV) through
// libdc1394: Format7 mode 0, RAW8 at the requested size, the packet size that gives the
// requested rate, the camera's own Bayer phase. The source talks to libdc1394 only
// through the IidcApi seam (Dc1394Api in iidc_dc1394.cpp is the real one), so that its
// negotiation and buffer handling are tested without a camera.
#pragma once

#include <stdint.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tandem/follower/runtime/frame_source.hpp"

namespace tandem::follower::runtime {

struct IidcFormat7Info {
  int max_width = 0, max_height = 0;         // px
  bool raw8 = false;                         // DC1394_COLOR_CODING_RAW8 offered
  std::optional<vision::PixelFormat> bayer;  // the sensor's colour filter (RAW8 phase)
  uint32_t packet_unit = 0, packet_max = 0;  // bytes per isochronous packet
};

struct IidcFrame {
  const uint8_t* data = nullptr;
  int width = 0, height = 0, stride = 0;
  uint64_t realtime_us = 0;  // libdc1394's timestamp: wall clock (gettimeofday), µs
  uint32_t sequence = 0;
};

// The libdc1394 calls the source makes, in its own terms. Failures return false (or an
// empty optional) with a message in last_error().
class IidcApi {
 public:
  virtual ~IidcApi() = default;
  virtual std::vector<uint64_t> cameras() = 0;  // GUIDs on the bus
  virtual bool open(uint64_t guid, std::string* model) = 0;
  virtual bool format7_info(IidcFormat7Info* info) = 0;
  virtual bool set_format7_raw8(int width, int height, uint32_t packet_bytes) = 0;
  // Sets the FRAME_RATE feature if the camera has one; *actual_hz is what it reports.
  virtual bool set_frame_rate(double hz, double* actual_hz) = 0;
  virtual bool start(int buffers) = 0;  // capture set-up + transmission on
  virtual void stop() = 0;
  virtual int fd() = 0;  // readable when a frame is ready
  enum class Dequeue : uint8_t { Frame, None, Error };
  virtual Dequeue dequeue(IidcFrame* frame) = 0;  // non-blocking
  virtual void enqueue() = 0;                     // returns the last dequeued frame
  const std::string& last_error() const { return error_; }

 protected:
  std::string error_;
};

// libdc1394's implementation (nullptr where this build has no libdc1394).
std::unique_ptr<IidcApi> make_dc1394_api();

class IidcSource final : public FrameSource {
 public:
  // guid 0: the first camera on the bus. Throws CameraError. `api` is owned.
  IidcSource(std::unique_ptr<IidcApi> api, uint64_t guid, const CameraRequest& request);
  ~IidcSource() override;
  IidcSource(const IidcSource&) = delete;
  IidcSource& operator=(const IidcSource&) = delete;

  ReadStatus read(uint64_t now_us, CameraFrame* out) override;
  int poll_fd() const override { return api_->fd(); }
  std::string describe() const override;
  vision::PixelFormat format() const { return format_; }
  uint32_t packet_bytes() const { return packet_bytes_; }

  // Isochronous bytes per packet for width x height RAW8 at rate_hz: a frame is spread
  // over the 8000 packets per second of the bus (125 µs cycle), rounded up to `unit`.
  static uint32_t packet_bytes_for(int width, int height, double rate_hz, uint32_t unit);

 private:
  [[noreturn]] void fail(const std::string& what);
  std::unique_ptr<IidcApi> api_;
  std::string name_;
  vision::PixelFormat format_ = vision::PixelFormat::BayerRggb;
  CameraRequest request_;
  uint32_t packet_bytes_ = 0;
  double rate_hz_ = 0;
  bool held_ = false;
  bool started_ = false;
};

}  // namespace tandem::follower::runtime
