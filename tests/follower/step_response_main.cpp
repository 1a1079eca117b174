// follower_step_response: the closed-loop step responses of docs/follower.md (control),
// the follower released 0.5 m from its setpoint along each axis, on the drone model.
//   follower_step_response [CONFIG.yaml] [--variant paper|improved]
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "closed_loop.hpp"

using namespace tandem;

int main(int argc, char** argv) {
  follower::FollowerConfig config;
  std::string variant;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--variant" && i + 1 < argc) {
      variant = argv[++i];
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
  if (!variant.empty()) {
    try {
      follower::apply_follower_yaml("control: {variant: " + variant + "}", "--variant", &config);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
  }
  std::printf(
      "variant %s; 0.5 m steps; band 5 cm\n",
      config.controller.variant == follower::ControllerVariant::Paper ? "paper" : "improved");
  std::printf("%-14s %9s %10s %9s %11s %9s %9s\n", "axis", "initial", "overshoot", "rise_s",
              "settling_s", "final_cm", "crossings");
  const char* names[] = {"longitudinal", "lateral", "height"};
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      follower_test::LoopOptions o;
      o.config = config;
      (axis == 0 ? o.offset_x_m : axis == 1 ? o.offset_y_m : o.offset_z_m) = 0.5 * sign;
      const follower_test::LoopResult r = follower_test::run_closed_loop(o);
      const follower_test::StepFigures s =
          follower_test::step_figures(r, axis, config.controller.setpoint_m, 0.05);
      std::printf("%-14s %+8.2fm %9.1f%% %9.2f %11.2f %9.2f %9d\n", names[axis], s.initial_m,
                  100 * s.overshoot_frac, s.rise_s, s.settling_s, 100 * s.final_abs_m,
                  s.zero_crossings);
    }
  }
  return 0;
}
