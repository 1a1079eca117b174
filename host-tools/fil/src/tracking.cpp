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
}  // namespace

TrackingStats tracking(const Rig& rig) {
  if (!rig.frame) throw std::logic_error("tracking(): no mission was started");
  const auto& sent = rig.sent_navdata();
  TrackingStats st;
  double sum_e = 0, sum_t = 0;
  size_t k = 0;
  for (const auto& s : rig.statuses) {
    if (s.msg.state != msg::MissionState::Fly) continue;
    // The last NavState completely received before this status.
    while (k + 1 < sent.size() && sent[k + 1].t_s + kNavFrameS <= s.t_s)
      ++k;
    if (sent.empty() || sent[k].t_s + kNavFrameS > s.t_s) continue;
    const Truth& tr = sent[k].truth;
    double tx, ty;
    rig.frame->to_firmware(tr.x_m, tr.y_m, &tx, &ty);
    const double spx = s.msg.setpoint_x_mm.raw(), spy = s.msg.setpoint_y_mm.raw();
    const double ex = s.msg.estimate_x_mm.raw(), ey = s.msg.estimate_y_mm.raw();
    const double e_est = std::hypot(ex - spx, ey - spy);
    const double e_true = std::hypot(tx - spx, ty - spy);
    st.max_estimate_mm = std::max(st.max_estimate_mm, e_est);
    st.max_true_mm = std::max(st.max_true_mm, e_true);
    st.max_odometry_mm = std::max(st.max_odometry_mm, std::hypot(tx - ex, ty - ey));
    st.max_alt_mm = std::max(
        st.max_alt_mm,
        std::fabs(static_cast<double>(s.msg.estimate_alt_mm.raw()) - s.msg.setpoint_alt_mm.raw()));
    const double dyaw = std::remainder(
        static_cast<double>(s.msg.estimate_yaw_mrad.raw()) - s.msg.setpoint_yaw_mrad.raw(),
        2000 * kPi);
    st.max_yaw_mrad = std::max(st.max_yaw_mrad, std::fabs(dyaw));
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
