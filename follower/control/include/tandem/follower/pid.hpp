// One PID axis of the follower's controller: derivative on the measurement (a setpoint
// change gives no kick; the rate comes from the pose filter, not from differencing a
// noisy error), a clamped integral that stops growing while the output saturates in the
// error's direction (anti-windup), and a symmetric output limit. Units are the caller's:
// the config keys that fill PidGains carry them (e.g. kp_per_m: PCMD fraction per metre).
#pragma once

namespace tandem::follower {

struct PidGains {
  double kp = 0;              // output per unit of error
  double ki = 0;              // output per unit of error and second
  double kd = 0;              // output per unit of measurement rate (error units per second)
  double integral_limit = 0;  // |i term| cap, output units
  double output_limit = 1;    // |output| cap, output units
};

// Terms of the last update, for the log (output units).
struct PidTerms {
  double p = 0, i = 0, d = 0, ff = 0, output = 0;
  bool saturated = false;
};

class Pid {
 public:
  Pid() = default;
  explicit Pid(const PidGains& gains) : gains_(gains) {}

  // error = setpoint - measurement; measurement_rate = d(measurement)/dt. The D term is
  // -kd * measurement_rate. feed_forward is added before the limit.
  double update(double error, double measurement_rate, double dt_s, double feed_forward = 0);
  void reset();

  const PidTerms& terms() const { return terms_; }
  const PidGains& gains() const { return gains_; }

 private:
  PidGains gains_;
  double integral_ = 0;  // output units (ki already applied)
  PidTerms terms_;
};

}  // namespace tandem::follower
