#include "tandem/sim/camera_view.hpp"

#include <algorithm>
#include <cmath>

#include "tandem/render/sphere_projection.hpp"

namespace tandem::sim::detail {

render::Scene camera_scene(const Scenario& s, const follower::PipelineConfig& pc,
                           const Kinematics& leader, const Kinematics& follower,
                           const std::vector<render::ClutterObject>& clutter, uint64_t frame_seed) {
  render::Scene sc;
  sc.camera = pc.camera;
  sc.pattern = pc.pattern;
  const Eigen::Isometry3d wl = world_ned_from_body(leader), wf = world_ned_from_body(follower);
  sc.world_from_leader = wl;
  sc.world_from_follower = wf;
  sc.world_from_camera = wf * pc.mount.body_from_camera;
  const auto ned = [](const Eigen::Vector3d& v) { return Eigen::Vector3d(v.x(), v.y(), -v.z()); };
  // Euler rates as body rates: the tilts are small (<= 12 deg).
  sc.leader_twist.linear_m_s = ned(leader.velocity_m_s);
  sc.leader_twist.angular_rad_s = wl.linear() * leader.rates_rad_s;
  const Eigen::Vector3d omega_f = wf.linear() * follower.rates_rad_s;
  sc.camera_twist.angular_rad_s = omega_f;
  sc.camera_twist.linear_m_s = ned(follower.velocity_m_s) +
                               omega_f.cross(wf.linear() * pc.mount.body_from_camera.translation());
  sc.sensor.exposure_s = s.exposure_ms / 1000;
  sc.sensor.read_noise_dn10 = 4 * s.read_noise_dn8;
  sc.sensor.photon_noise = s.photon_noise;
  if (!s.photon_noise && s.read_noise_dn8 == 0) sc.sensor.column_fpn_dn10 = 0;
  sc.sensor.psf_sigma_px = s.psf_sigma_px;
  sc.sensor.sensor_seed = s.seed;
  sc.clutter.count = 0;
  sc.extra_clutter = clutter;
  sc.seed = frame_seed;
  sc.ball_ground_truth = false;  // the simulation has the truth
  return sc;
}

ViewTruth view_truth(const render::Scene& sc) {
  ViewTruth t;
  const Eigen::Isometry3d wp = sc.world_from_leader * sc.pattern.leader_from_pattern;
  t.follower_in_pattern_m = wp.inverse() * sc.world_from_follower->translation();
  const auto yaw = [](const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); };
  t.relative_yaw_rad = std::remainder(
      yaw(sc.world_from_follower->linear()) - yaw(sc.world_from_leader.linear()), 2 * M_PI);
  return t;
}

Eigen::Vector4i detector_region(const render::Scene& sc, const vision::Detection& prev,
                                const vision::DetectorConfig& dc) {
  const auto& k = sc.camera.intrinsics();
  Eigen::Vector4i r(k.width, k.height, -1, -1);
  auto grow = [&](double x0, double y0, double x1, double y1) {
    r[0] = std::min(r[0], int(std::floor(x0)));
    r[1] = std::min(r[1], int(std::floor(y0)));
    r[2] = std::max(r[2], int(std::ceil(x1)));
    r[3] = std::max(r[3], int(std::ceil(y1)));
  };
  const double te = sc.sensor.exposure_s;
  const Eigen::Vector3d balls[3] = {sc.pattern.left, sc.pattern.middle, sc.pattern.right};
  // A ball's region grows by the blur (3 PSF sigmas) and the detector measures 3 cells
  // (6 px) beyond it: 10 px plus the blur.
  const double margin = 10 + 3 * sc.sensor.psf_sigma_px;
  for (double tau : {-0.5 * te, 0.0, 0.5 * te}) {
    auto at = [&](const Eigen::Isometry3d& p, const render::Twist& tw) {
      Eigen::Isometry3d q = p;
      const double a = tw.angular_rad_s.norm() * tau;
      if (a != 0)
        q.linear() =
            Eigen::AngleAxisd(a, tw.angular_rad_s.normalized()).toRotationMatrix() * p.linear();
      q.translation() += tw.linear_m_s * tau;
      return q;
    };
    const Eigen::Isometry3d cl = at(sc.world_from_camera, sc.camera_twist).inverse() *
                                 at(sc.world_from_leader, sc.leader_twist);
    for (const auto& b : balls) {
      const render::SphereSilhouette sil = render::sphere_silhouette(
          sc.camera, cl * (sc.pattern.leader_from_pattern * b), sc.pattern.ball_radius_m, 32);
      if (!sil.valid) return Eigen::Vector4i(0, 0, -1, -1);
      grow(sil.bbox_px[0] - margin, sil.bbox_px[1] - margin, sil.bbox_px[2] + margin,
           sil.bbox_px[3] + margin);
    }
  }
  // The tracking windows around the previous markers (Detector::track): their probes lie
  // within the window rounded out to whole cells, 2 px; 4 px for margin.
  for (int i = 0; i < std::min(prev.count, 3); ++i) {
    const auto& m = prev.markers[size_t(i)];
    const double half = dc.track_radius_scale * m.radius_px + dc.track_margin_px + 4;
    grow(m.x_px - half, m.y_px - half, m.x_px + half, m.y_px + half);
  }
  r[0] = std::max(r[0], 0);
  r[1] = std::max(r[1], 0);
  r[2] = std::min(r[2], k.width - 1);
  r[3] = std::min(r[3], k.height - 1);
  return r;
}

}  // namespace tandem::sim::detail
