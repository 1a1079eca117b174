// The follower's flight states and failsafes (docs/follower.md, states and failsafes).
// Pure: driven by good poses, the drone's NavState, the proxy's Heartbeat and operator
// commands, each with the time they are handled (us); tick() runs the timers.
//   Idle --Start--> TakeOff --NavState: take-off over--> Acquire --good pose--> Follow
//   Follow --no good pose for lost_hover_ms--> Lost (hover)
//   Lost --good pose--> Follow;  Lost --no good pose for lost_land_ms--> Land
//   any airborne state --operator Land/Quit, proxy failsafe Land, time-outs--> Land
//   Land --NavState landed--> Landed;  emergency in NavState --> Landed
#pragma once

#include <stdint.h>

#include "tandem/messages.hpp"

namespace tandem::follower {

enum class FollowerState : uint8_t { Idle, TakeOff, Acquire, Follow, Lost, Land, Landed };
const char* to_string(FollowerState s);

enum class OperatorCommand : uint8_t {
  Start,  // take off, then follow
  Land,
  Quit,  // land, then finish
};

// Why the supervisor last changed state (for the log and the tests).
enum class StateReason : uint8_t {
  None,
  OperatorStart,
  OperatorLand,
  OperatorQuit,
  Airborne,         // NavState: flying, the drone's own take-off over (Hovering/Flying)
  PoseAcquired,     // a good pose
  PoseLost,         // no good pose for lost_hover_ms
  PoseLostTooLong,  // no good pose for lost_land_ms
  TakeOffTimeout,
  AcquireTimeout,
  NavStateStale,  // no NavState for navstate_land_ms while airborne
  ProxyFailsafe,  // the proxy's Heartbeat reports failsafe Land
  DroneEmergency,
  DroneLowBattery,
  Touchdown,  // NavState reports landed
};
const char* to_string(StateReason r);

struct SupervisorConfig {
  double lost_hover_ms = 100;         // hover this long after the last good pose's capture
  double lost_land_ms = 5000;         // land this long after it
  double max_pose_age_ms = 100;       // never command from an older pose (capture to now)
  double takeoff_timeout_ms = 10000;  // NavState must report flying by then, else land
  double acquire_timeout_ms = 15000;  // first pose by then, else land
  // Airborne without NavState for navstate_timeout_ms: hold (Hover Commands, the state
  // kept) and resume when NavState shows the drone still flying; for navstate_land_ms:
  // land. 2500 ms outlasts the AR.Drone's 2 s com watchdog (no AT: it lands by itself), so
  // a drone-proxy restarted while its drone still flies is always taken up again.
  double navstate_timeout_ms = 500;
  double navstate_land_ms = 2500;
  bool land_on_low_battery = true;  // the drone's LowBattery flag lands the follower
};

// What the drone should be told now.
enum class Directive : uint8_t {
  None,     // send nothing (on the ground, idle)
  TakeOff,  // Command TakeOff
  Hover,    // Command Hover (PCMD hover flag)
  Follow,   // Command Move with the controller's output, if its pose is fresh, else Hover
  Land,     // Command Land
};

class Supervisor {
 public:
  Supervisor() = default;
  explicit Supervisor(const SupervisorConfig& config) : config_(config) {}

  void on_good_pose(uint64_t capture_us, uint64_t now_us);
  void on_navstate(const msg::NavState& nav, uint64_t now_us);
  void on_heartbeat(const msg::Heartbeat& hb, uint64_t now_us);
  void on_operator(OperatorCommand cmd, uint64_t now_us);
  void tick(uint64_t now_us);  // timers; the other handlers call it too
  // Nobody will Start another flight (the runtime's stdin closed, --exit-after-landing):
  // finished once Landed after a flight, at once if already Landed. Idle stays Idle.
  void finish_after_landing();

  Directive directive() const;  // call tick(now) first
  // A command computed from a pose captured at capture_us may be sent at now_us.
  bool pose_fresh(uint64_t capture_us, uint64_t now_us) const;

  FollowerState state() const { return state_; }
  StateReason reason() const { return reason_; }
  bool finished() const { return finished_; }
  // The last NavState's Flying flag.
  bool drone_flying() const { return drone_flying_; }
  bool proxy_hover() const { return proxy_hover_; }  // proxy failsafe Hover in force
  // No NavState for navstate_timeout_ms while airborne: Hover until it is back.
  bool navstate_lost() const { return navstate_lost_; }
  const SupervisorConfig& config() const { return config_; }

 private:
  void enter(FollowerState s, StateReason why, uint64_t now_us);
  void land(StateReason why, uint64_t now_us);
  bool airborne_state() const;
  static bool take_off_done(const msg::NavState& nav);

  SupervisorConfig config_;
  FollowerState state_ = FollowerState::Idle;
  StateReason reason_ = StateReason::None;
  uint64_t entered_us_ = 0;
  bool has_pose_ = false;
  uint64_t last_pose_us_ = 0;  // capture time of the last good pose
  bool has_nav_ = false;
  uint64_t last_nav_us_ = 0;
  bool drone_flying_ = false;
  bool proxy_hover_ = false;
  bool navstate_lost_ = false;
  bool quit_ = false;
  bool finish_after_landing_ = false;
  bool finished_ = false;
};

}  // namespace tandem::follower
