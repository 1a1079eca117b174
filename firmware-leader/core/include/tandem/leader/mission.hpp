// The leader's mission state machine (pure: inputs are NavStates, time and requests;
// the output is the state and the kind of Command to send).
//
//   Boot -> WaitLink -> Ready -(start)-> FlatTrim -> TakeOff -> Settle -> Fly
//        -> SettleEnd -> Land -> Done -(start)-> FlatTrim ...
//
// Failsafes, in flight (TakeOff .. SettleEnd, and the failsafe states):
//   - NavState older than stale_hover_ms: FailsafeHover (the drone's own hover); a fresh
//     NavState resumes the interrupted state (the figure clock was paused meanwhile);
//   - NavState older than stale_land_ms, drone emergency, low battery, com lost:
//     FailsafeLand, then Done once the drone reports landed;
//   - the first NavState after any boot shows the drone airborne (watchdog reset,
//     brown-out, power glitch in flight): FailsafeHover (ResetInFlight), then
//     FailsafeLand after failsafe_hover_ms. Take-off is only ever commanded after a
//     start request on the ground, so a reset in flight can never re-issue it;
//   - abort: FailsafeHover (Commanded), then FailsafeLand.
// Auto-start (auto_start_delay_ms > 0) is armed only after a power-on or external reset,
// never after a watchdog or brown-out reset. Times and thresholds are parameters.
#pragma once

#include <stdint.h>

#include "tandem/leader/params.hpp"
#include "tandem/messages.hpp"

namespace tandem {
namespace leader {

// X(enumerator, log name): why the MCU (re)started, as the reset flags tell.
#define TANDEM_LEADER_RESET_CAUSES(X) \
  X(PowerOn, "power-on")              \
  X(External, "external")             \
  X(Watchdog, "watchdog")             \
  X(BrownOut, "brown-out")

#define TANDEM_X_RESET_CAUSE(name, text) name,
enum class ResetCause : uint8_t { TANDEM_LEADER_RESET_CAUSES(TANDEM_X_RESET_CAUSE) };
#undef TANDEM_X_RESET_CAUSE

struct Transition {
  msg::MissionState to = msg::MissionState::Boot;
  msg::FailsafeCause cause = msg::FailsafeCause::None;
};

// Whether a NavState shows the drone in the air (or leaving/reaching the ground).
bool is_airborne(const msg::NavState& n);

class Mission {
 public:
  void boot(ResetCause cause, uint32_t now_ms);
  // A valid NavState arrived; `figure_done`: the figure's clock has passed its end.
  void on_navstate(const msg::NavState& n, uint32_t now_ms, bool figure_done, const Params& p);
  // Time-driven checks: staleness and failsafe timers. Call at least every 10 ms.
  void on_tick(uint32_t now_ms, const Params& p);
  // Whether a start request would be accepted now (on the ground, link fresh, healthy).
  bool can_start(uint32_t now_ms, const Params& p) const;
  // Starts the mission if can_start(); Ok or Rejected.
  msg::AckStatus start(uint32_t now_ms, const Params& p);
  msg::AckStatus abort(uint32_t now_ms);
  // The configured auto-start delay has elapsed in Ready (once per boot).
  bool auto_start_due(uint32_t now_ms, const Params& p) const;

  msg::MissionState state() const { return state_; }
  msg::FailsafeLevel failsafe_level() const;
  msg::FailsafeCause failsafe_cause() const;
  // Whether to send Commands at all (not before the link is up).
  bool has_command() const;
  // The Command mode for the current state; Move means "the controller's output".
  msg::CommandMode command_mode() const;
  bool on_ground_state() const;
  uint32_t state_since_ms() const { return since_ms_; }
  ResetCause reset_cause() const { return reset_cause_; }
  // Oldest state change not yet collected (for the Text log), false when none.
  bool pop_transition(Transition* out);

 private:
  void enter(msg::MissionState s, msg::FailsafeCause cause = msg::FailsafeCause::None);
  bool in_flight_state() const;

  msg::MissionState state_ = msg::MissionState::Boot;
  msg::MissionState resume_ = msg::MissionState::Boot;  // after a stale-link hover
  msg::FailsafeCause cause_ = msg::FailsafeCause::None;
  ResetCause reset_cause_ = ResetCause::PowerOn;
  uint32_t now_ms_ = 0;  // time of the call being handled
  uint32_t since_ms_ = 0;
  uint32_t last_nav_ms_ = 0;
  bool have_nav_ = false;
  bool airborne_ = false;
  bool emergency_ = false;
  bool low_battery_ = false;
  bool auto_armed_ = false;
  static constexpr uint8_t kQueue = 4;
  Transition queue_[kQueue];
  uint8_t queue_head_ = 0, queue_len_ = 0;
};

}  // namespace leader
}  // namespace tandem
