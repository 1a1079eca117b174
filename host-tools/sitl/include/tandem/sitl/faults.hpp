// The faults of a SITL run, as flags (`tandem sitl --kill-proxy follower@20+3 ...`), and
// their schedule: timed events the supervisor applies, plus the continuous impairments
// (serial bit errors, navdata loss and reordering). Pure: parsing and timelines only.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace tandem::sitl {

struct FaultError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum class Drone { Leader, Follower };
const char* to_string(Drone d);

// A fault from T for D seconds of the run (D = 0: an instant).
struct Window {
  double at_s = 0, for_s = 0;
  double end_s() const { return at_s + for_s; }
};

struct ProxyKill {
  Drone drone = Drone::Follower;
  Window window;  // killed at at_s, restarted at end_s()
};

struct FaultOptions {
  std::vector<ProxyKill> proxy_kills;    // --kill-proxy WHO@T+D
  std::vector<double> follower_kills_s;  // --kill-follower T
  double serial_ber = 0;                 // --ber: bit error rate on both serial lines
  std::vector<Window> console_noise;     // --console-noise T+D (leader's line)
  double navdata_loss = 0;               // --navdata-loss: probability per datagram
  double navdata_reorder = 0;            // --navdata-reorder: probability of holding one back
  std::vector<Window> occlusions;        // --occlude T+D (the scene blanks the pattern)
  bool any() const;
};

// "T" or "T+D" (seconds, T >= 0, D >= 0); `what` names the flag in errors.
Window parse_window(const std::string& text, const std::string& what, double default_for_s);
// "leader@T+D" / "follower@T+D"; D defaults to 3 s.
ProxyKill parse_proxy_kill(const std::string& text);
// A probability in [0, 1) ("0.01", "1e-3", "10%").
double parse_rate(const std::string& text, const std::string& what);

enum class FaultAction {
  KillProxy,
  RestartProxy,
  KillFollower,
  NoiseStart,
  NoiseStop,
  OcclusionStart,
  OcclusionStop
};
const char* to_string(FaultAction a);

struct FaultEvent {
  double t_s = 0;
  FaultAction action = FaultAction::KillProxy;
  Drone drone = Drone::Follower;  // for the proxy events
};

// Every timed event, in time order (ties keep the flag order); throws FaultError if two
// kills of one proxy overlap or an event lies beyond `duration_s`.
std::vector<FaultEvent> schedule(const FaultOptions& f, double duration_s);
// Whether the pattern is hidden at run time t.
bool occluded(const FaultOptions& f, double t_s);
// Whether the console-noise burst is on at run time t.
bool console_noisy(const FaultOptions& f, double t_s);

}  // namespace tandem::sitl
