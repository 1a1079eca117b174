// The follower's CSV log: one header line with units, one row per frame; numbers only
// apart from the status/state/reason names (their codes are numeric columns too, for
// PlotJuggler). Rows are formatted into a stack buffer: no allocation once `out` has room.
#include <cinttypes>
#include <cstdio>

#include "tandem/follower/follower.hpp"

namespace tandem::follower {

namespace {
const char* mode_name(msg::CommandMode m) {
  switch (m) {
    case msg::CommandMode::Hover:
      return "Hover";
    case msg::CommandMode::Move:
      return "Move";
    case msg::CommandMode::TakeOff:
      return "TakeOff";
    case msg::CommandMode::Land:
      return "Land";
    case msg::CommandMode::Emergency:
      return "Emergency";
    case msg::CommandMode::FlatTrim:
      return "FlatTrim";
    case msg::CommandMode::ResetEmergency:
      return "ResetEmergency";
  }
  return "?";
}

void append_terms(const PidTerms& t, char** p, const char* end) {
  *p += std::snprintf(*p, size_t(end - *p), ",%.5f,%.5f,%.5f,%.5f", t.p, t.i, t.d, t.ff);
}

void append_vec(const Eigen::Vector3d& v, char** p, const char* end) {
  *p += std::snprintf(*p, size_t(end - *p), ",%.4f,%.4f,%.4f", v.x(), v.y(), v.z());
}
}  // namespace

std::string csv_header() {
  std::string h =
      "time_s,processed_s,latency_ms,status,status_code,markers,pose_valid,"
      "raw_x_m,raw_y_m,raw_z_m,raw_yaw_rad,raw_bearing_rad,"
      "filtered_x_m,filtered_y_m,filtered_z_m,filtered_vx_m_s,filtered_vy_m_s,filtered_vz_m_s,"
      "filtered_yaw_rad,filtered_bearing_rad,setpoint_x_m,setpoint_y_m,setpoint_z_m,"
      "error_x_m,error_y_m,error_z_m";
  for (const char* axis : {"roll", "pitch", "gaz", "yaw"}) {
    for (const char* term : {"p", "i", "d", "ff"}) {
      h += std::string(",") + axis + "_" + term + "_frac";
    }
  }
  h += ",command_sent,command_mode,command_roll_frac,command_pitch_frac,command_gaz_frac,"
       "command_yaw_rate_frac,state,state_code,reason\n";
  return h;
}

void append_csv_row(const FrameRecord& r, std::string* out) {
  char buf[1024];
  char* p = buf;
  const char* end = buf + sizeof buf;
  p += std::snprintf(p, size_t(end - p), "%.6f,%.6f,%.3f,%s,%d,%d,%d", double(r.capture_us) * 1e-6,
                     double(r.processed_us) * 1e-6, r.latency_ms, to_string(r.status),
                     int(r.status), r.markers, r.pose_valid ? 1 : 0);
  append_vec(r.raw_position_m, &p, end);
  p += std::snprintf(p, size_t(end - p), ",%.5f,%.5f", r.raw_yaw_rad, r.raw_bearing_rad);
  append_vec(r.filtered_position_m, &p, end);
  append_vec(r.filtered_velocity_m_s, &p, end);
  p += std::snprintf(p, size_t(end - p), ",%.5f,%.5f", r.filtered_yaw_rad, r.filtered_bearing_rad);
  append_vec(r.setpoint_m, &p, end);
  append_vec(r.error_m, &p, end);
  append_terms(r.terms.roll, &p, end);
  append_terms(r.terms.pitch, &p, end);
  append_terms(r.terms.gaz, &p, end);
  append_terms(r.terms.yaw, &p, end);
  p += std::snprintf(p, size_t(end - p), ",%d,%s,%.5f,%.5f,%.5f,%.5f,%s,%d,%s\n",
                     r.command_sent ? 1 : 0, r.command_sent ? mode_name(r.command.mode) : "",
                     r.command.roll.to_double(), r.command.pitch.to_double(),
                     r.command.gaz.to_double(), r.command.yaw_rate.to_double(), to_string(r.state),
                     int(r.state), to_string(r.reason));
  out->append(buf, size_t(p - buf));
}

}  // namespace tandem::follower
