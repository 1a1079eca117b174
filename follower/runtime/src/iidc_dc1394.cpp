// IidcApi over libdc1394 (Debian libdc1394-dev): the object library
// tandem_follower_dc1394, linked by the programs that have libdc1394 (the host follower,
// the armhf IIDC bundle); the others get iidc_unavailable.cpp's make_dc1394_api().
#include <dc1394/dc1394.h>

#include "tandem/follower/runtime/iidc_source.hpp"

namespace tandem::follower::runtime {

namespace {

constexpr dc1394video_mode_t kMode = DC1394_VIDEO_MODE_FORMAT7_0;

class Dc1394Api final : public IidcApi {
 public:
  ~Dc1394Api() override {
    if (cam_) dc1394_camera_free(cam_);
    if (bus_) dc1394_free(bus_);
  }
  std::vector<uint64_t> cameras() override {
    std::vector<uint64_t> out;
    bus_ = bus_ ? bus_ : dc1394_new();
    if (!bus_) {
      error_ = "dc1394_new failed (no FireWire/USB access?)";
      return out;
    }
    dc1394camera_list_t* list = nullptr;
    if (!ok(dc1394_camera_enumerate(bus_, &list))) return out;
    for (uint32_t i = 0; i < list->num; ++i)
      out.push_back(list->ids[i].guid);
    dc1394_camera_free_list(list);
    return out;
  }
  bool open(uint64_t guid, std::string* model) override {
    cam_ = dc1394_camera_new(bus_, guid);
    if (!cam_) {
      error_ = "dc1394_camera_new failed";
      return false;
    }
    *model = std::string(cam_->vendor ? cam_->vendor : "") + " " + (cam_->model ? cam_->model : "");
    return ok(dc1394_video_set_iso_speed(cam_, DC1394_ISO_SPEED_400));
  }
  bool format7_info(IidcFormat7Info* info) override {
    uint32_t w = 0, h = 0;
    if (!ok(dc1394_format7_get_max_image_size(cam_, kMode, &w, &h))) return false;
    info->max_width = int(w), info->max_height = int(h);
    dc1394color_codings_t codings;
    if (!ok(dc1394_format7_get_color_codings(cam_, kMode, &codings))) return false;
    for (uint32_t i = 0; i < codings.num; ++i)
      info->raw8 = info->raw8 || codings.codings[i] == DC1394_COLOR_CODING_RAW8;
    dc1394color_filter_t filter;
    if (dc1394_format7_get_color_filter(cam_, kMode, &filter) == DC1394_SUCCESS) {
      switch (filter) {
        case DC1394_COLOR_FILTER_RGGB:
          info->bayer = vision::PixelFormat::BayerRggb;
          break;
        case DC1394_COLOR_FILTER_GBRG:
          info->bayer = vision::PixelFormat::BayerGbrg;
          break;
        case DC1394_COLOR_FILTER_GRBG:
          info->bayer = vision::PixelFormat::BayerGrbg;
          break;
        case DC1394_COLOR_FILTER_BGGR:
          info->bayer = vision::PixelFormat::BayerBggr;
          break;
      }
    }
    return ok(
        dc1394_format7_get_packet_parameters(cam_, kMode, &info->packet_unit, &info->packet_max));
  }
  bool set_format7_raw8(int width, int height, uint32_t packet_bytes) override {
    return ok(dc1394_video_set_mode(cam_, kMode)) &&
           ok(dc1394_format7_set_roi(cam_, kMode, DC1394_COLOR_CODING_RAW8, int32_t(packet_bytes),
                                     0, 0, int32_t(width), int32_t(height)));
  }
  bool set_frame_rate(double hz, double* actual_hz) override {
    dc1394bool_t present = DC1394_FALSE;
    if (dc1394_feature_is_present(cam_, DC1394_FEATURE_FRAME_RATE, &present) != DC1394_SUCCESS ||
        !present)
      return false;
    dc1394_feature_set_mode(cam_, DC1394_FEATURE_FRAME_RATE, DC1394_FEATURE_MODE_MANUAL);
    dc1394_feature_set_absolute_control(cam_, DC1394_FEATURE_FRAME_RATE, DC1394_ON);
    dc1394_feature_set_absolute_value(cam_, DC1394_FEATURE_FRAME_RATE, float(hz));
    float v = 0;
    if (dc1394_feature_get_absolute_value(cam_, DC1394_FEATURE_FRAME_RATE, &v) != DC1394_SUCCESS)
      return false;
    *actual_hz = v;
    return true;
  }
  bool start(int buffers) override {
    return ok(dc1394_capture_setup(cam_, uint32_t(buffers), DC1394_CAPTURE_FLAGS_DEFAULT)) &&
           ok(dc1394_video_set_transmission(cam_, DC1394_ON));
  }
  void stop() override {
    dc1394_video_set_transmission(cam_, DC1394_OFF);
    dc1394_capture_stop(cam_);
  }
  int fd() override { return cam_ ? dc1394_capture_get_fileno(cam_) : -1; }
  Dequeue dequeue(IidcFrame* f) override {
    frame_ = nullptr;
    if (!ok(dc1394_capture_dequeue(cam_, DC1394_CAPTURE_POLICY_POLL, &frame_)))
      return Dequeue::Error;
    if (!frame_) return Dequeue::None;
    f->data = frame_->image;
    f->width = int(frame_->size[0]), f->height = int(frame_->size[1]);
    f->stride = int(frame_->stride);
    f->realtime_us = frame_->timestamp;
    f->sequence = seq_++;
    return Dequeue::Frame;
  }
  void enqueue() override {
    if (frame_) dc1394_capture_enqueue(cam_, frame_);
    frame_ = nullptr;
  }

 private:
  bool ok(dc1394error_t e) {
    if (e == DC1394_SUCCESS) return true;
    const char* s = dc1394_error_get_string(e);
    error_ = s ? s : "libdc1394 error";
    return false;
  }
  dc1394_t* bus_ = nullptr;
  dc1394camera_t* cam_ = nullptr;
  dc1394video_frame_t* frame_ = nullptr;
  uint32_t seq_ = 0;
};

}  // namespace

std::unique_ptr<IidcApi> make_dc1394_api() {
  return std::make_unique<Dc1394Api>();
}

}  // namespace tandem::follower::runtime
