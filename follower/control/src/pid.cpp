#include "tandem/follower/pid.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::follower {

double Pid::update(double error, double measurement_rate, double dt_s, double feed_forward) {
  const PidGains& g = gains_;
  terms_.p = g.kp * error;
  terms_.d = -g.kd * measurement_rate;
  terms_.ff = feed_forward;
  if (dt_s > 0 && g.ki != 0) {
    const double candidate =
        std::clamp(integral_ + g.ki * error * dt_s, -g.integral_limit, g.integral_limit);
    // Anti-windup: while the output is saturated in the error's direction, integrating
    // further only stores a kick for later.
    const double unclamped = terms_.p + candidate + terms_.d + feed_forward;
    const bool winding = std::fabs(unclamped) > g.output_limit && (unclamped > 0) == (error > 0) &&
                         std::fabs(candidate) > std::fabs(integral_);
    if (!winding) integral_ = candidate;
  }
  terms_.i = integral_;
  const double u = terms_.p + terms_.i + terms_.d + terms_.ff;
  terms_.saturated = std::fabs(u) > g.output_limit;
  terms_.output = std::clamp(u, -g.output_limit, g.output_limit);
  return terms_.output;
}

void Pid::reset() {
  integral_ = 0;
  terms_ = PidTerms{};
}

}  // namespace tandem::follower
