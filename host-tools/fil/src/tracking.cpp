#include "tandem/leader_fil/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tandem::leader_fil {

namespace {
// A NavState frame (32 bytes at 115200 8N1) is on the wire for 2.78 ms.
constexpr double kNavFrameS = 32 * 10 / 115200.0 + 1e-4;
constexpr double kPi = std::numbers::pi;

TrackingSample sample(const Rig& rig, const Received<msg::TrajectoryStatus>& s, const Truth& tr) {
  TrackingSample out;
  out.t_s = s.t_s;
  rig.frame->to_firmware(tr.x_m, tr.y_m, &out.true_mm[0], &out.true_mm[1]);
  out.true_mm[2] = tr.alt_m * 1000;
  out.setpoint_mm[0] = s.msg.setpoint_x_mm.raw();
  out.setpoint_mm[1] = s.msg.setpoint_y_mm.raw();
  out.setpoint_mm[2] = s.msg.setpoint_alt_mm.raw();
  out.estimate_mm[0] = s.msg.estimate_x_mm.raw();
  out.estimate_mm[1] = s.msg.estimate_y_mm.raw();
  out.estimate_mm[2] = s.msg.estimate_alt_mm.raw();
  out.yaw_error_mrad = std::remainder(
      static_cast<double>(s.msg.estimate_yaw_mrad.raw()) - s.msg.setpoint_yaw_mrad.raw(),
      2000 * kPi);
  return out;
}
}  // namespace

std::vector<TrackingSample> tracking_samples(const Rig& rig) {
  if (!rig.frame) throw std::logic_error("tracking(): no mission was started");
  const auto& sent = rig.sent_navdata();
  std::vector<TrackingSample> out;
  size_t k = 0;
  for (const auto& s : rig.statuses) {
    if (s.msg.state != msg::MissionState::Fly) continue;
    // The last NavState completely received before this status.
    while (k + 1 < sent.size() && sent[k + 1].t_s + kNavFrameS <= s.t_s)
      ++k;
    if (sent.empty() || sent[k].t_s + kNavFrameS > s.t_s) continue;
    out.push_back(sample(rig, s, sent[k].truth));
  }
  return out;
}

TrackingStats tracking(const Rig& rig) {
  TrackingStats st;
  double sum_e = 0, sum_t = 0;
  for (const TrackingSample& s : tracking_samples(rig)) {
    const double* sp = s.setpoint_mm;
    const double e_est = std::hypot(s.estimate_mm[0] - sp[0], s.estimate_mm[1] - sp[1]);
    const double e_true = std::hypot(s.true_mm[0] - sp[0], s.true_mm[1] - sp[1]);
    st.max_estimate_mm = std::max(st.max_estimate_mm, e_est);
    st.max_true_mm = std::max(st.max_true_mm, e_true);
    st.max_odometry_mm = std::max(st.max_odometry_mm, std::hypot(s.true_mm[0] - s.estimate_mm[0],
                                                                 s.true_mm[1] - s.estimate_mm[1]));
    st.max_alt_mm = std::max(st.max_alt_mm, std::fabs(s.estimate_mm[2] - sp[2]));
    st.max_yaw_mrad = std::max(st.max_yaw_mrad, std::fabs(s.yaw_error_mrad));
    sum_e += e_est * e_est;
    sum_t += e_true * e_true;
    ++st.samples;
  }
  if (st.samples != 0) {
    st.rms_estimate_mm = std::sqrt(sum_e / st.samples);
    st.rms_true_mm = std::sqrt(sum_t / st.samples);
  }
  return st;
}

}  // namespace tandem::leader_fil
