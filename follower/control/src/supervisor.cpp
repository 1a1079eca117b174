#include "tandem/follower/supervisor.hpp"

namespace tandem::follower {

namespace {
bool older_than(uint64_t since_us, uint64_t now_us, double limit_ms) {
  return now_us > since_us && double(now_us - since_us) > limit_ms * 1e3;
}
}  // namespace

const char* to_string(FollowerState s) {
  switch (s) {
    case FollowerState::Idle:
      return "Idle";
    case FollowerState::TakeOff:
      return "TakeOff";
    case FollowerState::Acquire:
      return "Acquire";
    case FollowerState::Follow:
      return "Follow";
    case FollowerState::Lost:
      return "Lost";
    case FollowerState::Land:
      return "Land";
    case FollowerState::Landed:
      return "Landed";
  }
  return "?";
}

const char* to_string(StateReason r) {
  switch (r) {
    case StateReason::None:
      return "None";
    case StateReason::OperatorStart:
      return "OperatorStart";
    case StateReason::OperatorLand:
      return "OperatorLand";
    case StateReason::OperatorQuit:
      return "OperatorQuit";
    case StateReason::Airborne:
      return "Airborne";
    case StateReason::PoseAcquired:
      return "PoseAcquired";
    case StateReason::PoseLost:
      return "PoseLost";
    case StateReason::PoseLostTooLong:
      return "PoseLostTooLong";
    case StateReason::TakeOffTimeout:
      return "TakeOffTimeout";
    case StateReason::AcquireTimeout:
      return "AcquireTimeout";
    case StateReason::NavStateStale:
      return "NavStateStale";
    case StateReason::ProxyFailsafe:
      return "ProxyFailsafe";
    case StateReason::DroneEmergency:
      return "DroneEmergency";
    case StateReason::DroneLowBattery:
      return "DroneLowBattery";
    case StateReason::Touchdown:
      return "Touchdown";
  }
  return "?";
}

// The AR.Drone raises its Flying flag when the motors start; its own take-off (which
// ignores PCMD) is over only when ctrl_state leaves TakingOff for Hovering or Flying.
// Acquiring earlier would follow with commands the drone drops.
bool Supervisor::take_off_done(const msg::NavState& nav) {
  return nav.flags.has(msg::NavFlags::kFlying) &&
         (nav.ctrl_state == msg::CtrlState::Hovering || nav.ctrl_state == msg::CtrlState::Flying);
}

bool Supervisor::airborne_state() const {
  return state_ == FollowerState::TakeOff || state_ == FollowerState::Acquire ||
         state_ == FollowerState::Follow || state_ == FollowerState::Lost;
}

void Supervisor::enter(FollowerState s, StateReason why, uint64_t now_us) {
  state_ = s;
  reason_ = why;
  entered_us_ = now_us;
  if (s == FollowerState::Landed && (quit_ || finish_after_landing_)) finished_ = true;
}

void Supervisor::finish_after_landing() {
  finish_after_landing_ = true;
  if (state_ == FollowerState::Landed) finished_ = true;
}

void Supervisor::land(StateReason why, uint64_t now_us) {
  if (airborne_state()) enter(FollowerState::Land, why, now_us);
}

bool Supervisor::pose_fresh(uint64_t capture_us, uint64_t now_us) const {
  return capture_us <= now_us && double(now_us - capture_us) <= config_.max_pose_age_ms * 1e3;
}

void Supervisor::on_good_pose(uint64_t capture_us, uint64_t now_us) {
  if (pose_fresh(capture_us, now_us) && (!has_pose_ || capture_us > last_pose_us_)) {
    has_pose_ = true;
    last_pose_us_ = capture_us;
    if (state_ == FollowerState::Acquire || state_ == FollowerState::Lost) {
      enter(FollowerState::Follow, StateReason::PoseAcquired, now_us);
    }
  }
  tick(now_us);
}

void Supervisor::on_navstate(const msg::NavState& nav, uint64_t now_us) {
  has_nav_ = true;
  navstate_lost_ = false;  // the link is back: the checks below see whether the drone flies
  last_nav_us_ = now_us;
  drone_flying_ = nav.flags.has(msg::NavFlags::kFlying);
  if (nav.flags.has(msg::NavFlags::kEmergency)) {
    // Motors off: nothing left to command in flight.
    if (state_ != FollowerState::Idle && state_ != FollowerState::Landed) {
      enter(FollowerState::Landed, StateReason::DroneEmergency, now_us);
    }
  } else if (state_ == FollowerState::TakeOff && take_off_done(nav)) {
    enter(FollowerState::Acquire, StateReason::Airborne, now_us);
  } else if (state_ != FollowerState::TakeOff &&
             (airborne_state() || state_ == FollowerState::Land) && !drone_flying_ &&
             nav.ctrl_state == msg::CtrlState::Landed) {
    enter(FollowerState::Landed, StateReason::Touchdown, now_us);  // landed (or was landed)
  } else if (config_.land_on_low_battery && nav.flags.has(msg::NavFlags::kLowBattery)) {
    land(StateReason::DroneLowBattery, now_us);
  }
  tick(now_us);
}

void Supervisor::on_heartbeat(const msg::Heartbeat& hb, uint64_t now_us) {
  if (hb.node == msg::NodeId::Proxy) {
    proxy_hover_ = hb.failsafe == msg::FailsafeLevel::Hover;
    if (hb.failsafe == msg::FailsafeLevel::Land) land(StateReason::ProxyFailsafe, now_us);
  }
  tick(now_us);
}

void Supervisor::on_operator(OperatorCommand cmd, uint64_t now_us) {
  const bool grounded = state_ == FollowerState::Idle || state_ == FollowerState::Landed;
  switch (cmd) {
    case OperatorCommand::Start:
      if (grounded && !quit_) enter(FollowerState::TakeOff, StateReason::OperatorStart, now_us);
      break;
    case OperatorCommand::Land:
      land(StateReason::OperatorLand, now_us);
      break;
    case OperatorCommand::Quit:
      quit_ = true;
      if (grounded) {
        finished_ = true;
      } else {
        land(StateReason::OperatorQuit, now_us);
      }
      break;
  }
  tick(now_us);
}

void Supervisor::tick(uint64_t now_us) {
  if (airborne_state() && has_nav_) {
    if (older_than(last_nav_us_, now_us, config_.navstate_land_ms)) {
      navstate_lost_ = false;
      land(StateReason::NavStateStale, now_us);
      return;
    }
    navstate_lost_ = older_than(last_nav_us_, now_us, config_.navstate_timeout_ms);
  }
  switch (state_) {
    case FollowerState::TakeOff:
      if (older_than(entered_us_, now_us, config_.takeoff_timeout_ms)) {
        land(StateReason::TakeOffTimeout, now_us);
      }
      break;
    case FollowerState::Acquire:
      if (older_than(entered_us_, now_us, config_.acquire_timeout_ms)) {
        land(StateReason::AcquireTimeout, now_us);
      }
      break;
    case FollowerState::Follow:
      if (older_than(last_pose_us_, now_us, config_.lost_hover_ms)) {
        enter(FollowerState::Lost, StateReason::PoseLost, now_us);
      }
      [[fallthrough]];
    case FollowerState::Lost:
      if (older_than(last_pose_us_, now_us, config_.lost_land_ms)) {
        land(StateReason::PoseLostTooLong, now_us);
      }
      break;
    default:
      break;
  }
}

Directive Supervisor::directive() const {
  if (navstate_lost_ && airborne_state()) return Directive::Hover;
  switch (state_) {
    case FollowerState::Idle:
    case FollowerState::Landed:
      return Directive::None;
    case FollowerState::TakeOff:
      return Directive::TakeOff;
    case FollowerState::Acquire:
    case FollowerState::Lost:
      return Directive::Hover;
    case FollowerState::Follow:
      return proxy_hover_ ? Directive::Hover : Directive::Follow;
    case FollowerState::Land:
      return Directive::Land;
  }
  return Directive::Hover;
}

}  // namespace tandem::follower
