// follower_step_response: the gain derivation and the closed-loop step responses of
// docs/follower.md (control): the drone model's identified step response, the gains it
// gives, then the follower released 0.5 m from its setpoint along each axis.
//   follower_step_response [CONFIG.yaml] [--variant paper|improved] [--filter low-pass|alpha-beta]
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "closed_loop.hpp"
#include "model_identification.hpp"

using namespace tandem;

int main(int argc, char** argv) {
  follower::FollowerConfig config;
  std::string variant, filter;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--variant" && i + 1 < argc) {
      variant = argv[++i];
    } else if (a == "--filter" && i + 1 < argc) {
      filter = argv[++i];
    } else {
      std::ifstream in(a);
      if (!in) {
        std::fprintf(stderr, "follower_step_response: cannot read %s\n", a.c_str());
        return 2;
      }
      std::stringstream ss;
      ss << in.rdbuf();
      try {
        config = follower::parse_follower_yaml(ss.str(), a);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
      }
    }
  }
  if (!variant.empty() || !filter.empty()) {
    try {
      if (!variant.empty())
        follower::apply_follower_yaml("control: {variant: " + variant + "}", "--variant", &config);
      if (!filter.empty())
        follower::apply_follower_yaml("filter: {kind: " + filter + "}", "--filter", &config);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
  }
  const follower_test::IdentifiedModel id = follower_test::identify_drone_model();
  std::printf(
      "drone model: tilt lag %.3f s, %.2f m/s^2 per unit roll/pitch, drag %.3f /s; climb %.3f m/s "
      "per unit gaz, lag %.3f s; yaw %.3f rad/s per unit, lag %.3f s\n",
      id.tilt_tau_s, id.accel_per_frac_m_s2, id.drag_per_s, id.vz_per_frac_m_s, id.vz_tau_s,
      id.yaw_rate_per_frac_rad_s, id.yaw_tau_s);
  const follower_test::DerivedGains g = follower_test::derive_gains(
      id, follower_test::kHorizontalWn, follower_test::kHeightWn, follower_test::kYawWn);
  std::printf(
      "derived (zeta 1; wn %.1f / %.1f / %.1f rad/s): roll/pitch kp %.3f kd %.3f, height kp %.3f "
      "kd %.3f, yaw kp %.3f\n",
      follower_test::kHorizontalWn, follower_test::kHeightWn, follower_test::kYawWn,
      g.horizontal_kp, g.horizontal_kd, g.height_kp, g.height_kd, g.yaw_kp);
  const follower::ControllerConfig& k = config.controller;
  std::printf(
      "in use: roll kp %.3f kd %.3f, pitch kp %.3f kd %.3f, height kp %.3f kd %.3f, yaw kp "
      "%.3f\n\n",
      k.lateral.kp, k.lateral.kd, k.longitudinal.kp, k.longitudinal.kd, k.height.kp, k.height.kd,
      k.yaw.kp);
  std::printf("variant %s, filter %s; 0.5 m steps; band 5 cm\n",
              k.variant == follower::ControllerVariant::Paper ? "paper" : "improved",
              config.filter.kind == follower::FilterKind::LowPass ? "low-pass" : "alpha-beta");
  std::printf(
      "| axis | initial | overshoot | rise (10 %%) s | settling (5 cm) s | final cm | crossings "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  const char* names[] = {"longitudinal", "lateral", "height"};
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      follower_test::LoopOptions o;
      o.config = config;
      (axis == 0 ? o.offset_x_m : axis == 1 ? o.offset_y_m : o.offset_z_m) = 0.5 * sign;
      const follower_test::LoopResult r = follower_test::run_closed_loop(o);
      const follower_test::StepFigures s =
          follower_test::step_figures(r, axis, config.controller.setpoint_m, 0.05);
      std::printf("| %s | %+.2f m | %.1f %% | %.2f | %.2f | %.2f | %d |\n", names[axis],
                  s.initial_m, 100 * s.overshoot_frac, s.rise_s, s.settling_s, 100 * s.final_abs_m,
                  s.zero_crossings);
    }
  }
  return 0;
}
