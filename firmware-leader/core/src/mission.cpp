#include "tandem/leader/mission.hpp"

namespace tandem {
namespace leader {

using msg::CtrlState;
using msg::FailsafeCause;
using msg::MissionState;
using msg::NavFlags;

bool is_airborne(const msg::NavState& n) {
  switch (n.ctrl_state) {
    case CtrlState::TakingOff:
    case CtrlState::Flying:
    case CtrlState::Hovering:
    case CtrlState::Landing:
    case CtrlState::GotoFix:
    case CtrlState::Looping:
      return true;
    default:
      return n.flags.has(NavFlags::kFlying);
  }
}

namespace {
uint32_t ms(const Params& p, ParamId id) {
  return static_cast<uint32_t>(p[id]);
}
}  // namespace

void Mission::boot(ResetCause cause, uint32_t now_ms) {
  reset_cause_ = cause;
  auto_armed_ = cause == ResetCause::PowerOn || cause == ResetCause::External;
  have_nav_ = false;
  now_ms_ = now_ms;
  enter(MissionState::WaitLink);
}

void Mission::enter(MissionState s, FailsafeCause cause) {
  state_ = s;
  cause_ = cause;
  since_ms_ = now_ms_;
  if (queue_len_ == kQueue) {  // keep the newest: drop the oldest
    queue_head_ = static_cast<uint8_t>((queue_head_ + 1) % kQueue);
    --queue_len_;
  }
  Transition& t = queue_[(queue_head_ + queue_len_) % kQueue];
  t.to = s;
  t.cause = cause;
  ++queue_len_;
}

bool Mission::pop_transition(Transition* out) {
  if (queue_len_ == 0) return false;
  *out = queue_[queue_head_];
  queue_head_ = static_cast<uint8_t>((queue_head_ + 1) % kQueue);
  --queue_len_;
  return true;
}

bool Mission::in_flight_state() const {
  return state_ >= MissionState::TakeOff && state_ <= MissionState::SettleEnd;
}

bool Mission::on_ground_state() const {
  return state_ <= MissionState::Ready || state_ == MissionState::Done;
}

void Mission::on_navstate(const msg::NavState& n, uint32_t now_ms, bool figure_done,
                          const Params& p) {
  now_ms_ = now_ms;
  have_nav_ = true;
  last_nav_ms_ = now_ms;
  airborne_ = is_airborne(n);
  emergency_ = n.flags.has(NavFlags::kEmergency);
  low_battery_ =
      n.flags.has(NavFlags::kLowBattery) || n.battery_pct.raw() < p[ParamId::BatteryMinPct];
  const uint32_t elapsed = now_ms - since_ms_;

  // Drone faults take precedence over the plan while in the air.
  if (in_flight_state() || state_ == MissionState::FailsafeHover) {
    const FailsafeCause fault = emergency_                        ? FailsafeCause::DroneEmergency
                                : low_battery_                    ? FailsafeCause::LowBattery
                                : n.flags.has(NavFlags::kComLost) ? FailsafeCause::ComLost
                                                                  : FailsafeCause::None;
    if (fault != FailsafeCause::None) return enter(MissionState::FailsafeLand, fault);
  }

  MissionState next = state_;
  switch (state_) {
    case MissionState::Boot:
    case MissionState::WaitLink:
      if (airborne_) return enter(MissionState::FailsafeHover, FailsafeCause::ResetInFlight);
      next = MissionState::Ready;
      break;
    case MissionState::FlatTrim:
      if (elapsed >= ms(p, ParamId::FlatTrimTimeMs)) next = MissionState::TakeOff;
      break;
    case MissionState::TakeOff:
      if (n.flags.has(NavFlags::kFlying) &&
          (n.ctrl_state == CtrlState::Hovering || n.ctrl_state == CtrlState::Flying)) {
        next = MissionState::Settle;
      } else if (elapsed >= ms(p, ParamId::TakeoffTimeoutMs)) {
        next = MissionState::Land;
      }
      break;
    case MissionState::Settle:
    case MissionState::SettleEnd:
      if (elapsed >= ms(p, ParamId::SettleTimeMs))
        next = state_ == MissionState::Settle ? MissionState::Fly : MissionState::Land;
      break;
    case MissionState::Fly:
      if (figure_done) next = MissionState::SettleEnd;
      break;
    case MissionState::Land:
    case MissionState::FailsafeLand:
      if (!airborne_) next = MissionState::Done;
      break;
    case MissionState::FailsafeHover:
      if (!airborne_) {
        next = MissionState::Done;
      } else if (cause_ == FailsafeCause::NavdataStale) {
        next = resume_;  // link back before stale_land_ms: carry on
      } else if (elapsed >= ms(p, ParamId::FailsafeHoverMs)) {
        return enter(MissionState::FailsafeLand, cause_);
      }
      break;
    default:  // Ready, Done
      break;
  }
  if (next != state_) enter(next);
}

void Mission::on_tick(uint32_t now_ms, const Params& p) {
  if (!have_nav_) return;
  now_ms_ = now_ms;
  const uint32_t age = now_ms - last_nav_ms_;
  if (age > ms(p, ParamId::StaleLandMs)) {
    if (in_flight_state() || state_ == MissionState::FailsafeHover ||
        state_ == MissionState::Land) {
      enter(MissionState::FailsafeLand, FailsafeCause::NavdataStale);
    } else if (state_ != MissionState::FailsafeLand) {
      have_nav_ = false;  // link lost on the ground: wait for it again
      enter(MissionState::WaitLink);
    }
  } else if (age > ms(p, ParamId::StaleHoverMs) && in_flight_state()) {
    resume_ = state_;
    enter(MissionState::FailsafeHover, FailsafeCause::NavdataStale);
  } else if (state_ == MissionState::FailsafeHover && cause_ != FailsafeCause::NavdataStale &&
             now_ms - since_ms_ >= ms(p, ParamId::FailsafeHoverMs)) {
    enter(MissionState::FailsafeLand, cause_);
  }
}

bool Mission::can_start(uint32_t now_ms, const Params& p) const {
  return (state_ == MissionState::Ready || state_ == MissionState::Done) && have_nav_ &&
         now_ms - last_nav_ms_ <= ms(p, ParamId::StaleHoverMs) && !airborne_ && !emergency_ &&
         !low_battery_;
}

msg::AckStatus Mission::start(uint32_t now_ms, const Params& p) {
  if (!can_start(now_ms, p)) return msg::AckStatus::Rejected;
  auto_armed_ = false;
  now_ms_ = now_ms;
  enter(p[ParamId::FlatTrimTimeMs] > 0 ? MissionState::FlatTrim : MissionState::TakeOff);
  return msg::AckStatus::Ok;
}

bool Mission::auto_start_due(uint32_t now_ms, const Params& p) const {
  const uint32_t delay_ms = 1000u * ms(p, ParamId::AutoStartDelayS);
  return auto_armed_ && delay_ms > 0 && state_ == MissionState::Ready &&
         now_ms - since_ms_ >= delay_ms;
}

msg::AckStatus Mission::abort(uint32_t now_ms) {
  now_ms_ = now_ms;
  auto_armed_ = false;
  if (in_flight_state()) {
    enter(MissionState::FailsafeHover, FailsafeCause::Commanded);
  } else if (state_ == MissionState::FlatTrim) {
    enter(MissionState::Ready);
  } else if (state_ == MissionState::FailsafeHover) {
    enter(MissionState::FailsafeLand, FailsafeCause::Commanded);
  }
  return msg::AckStatus::Ok;
}

msg::FailsafeLevel Mission::failsafe_level() const {
  return state_ == MissionState::FailsafeHover  ? msg::FailsafeLevel::Hover
         : state_ == MissionState::FailsafeLand ? msg::FailsafeLevel::Land
                                                : msg::FailsafeLevel::None;
}

msg::FailsafeCause Mission::failsafe_cause() const {
  return failsafe_level() == msg::FailsafeLevel::None ? FailsafeCause::None : cause_;
}

bool Mission::has_command() const {
  return state_ > MissionState::WaitLink;
}

msg::CommandMode Mission::command_mode() const {
  switch (state_) {
    case MissionState::FlatTrim:
      return msg::CommandMode::FlatTrim;
    case MissionState::TakeOff:
      return msg::CommandMode::TakeOff;
    case MissionState::Settle:
    case MissionState::Fly:
    case MissionState::SettleEnd:
      return msg::CommandMode::Move;
    case MissionState::FailsafeHover:
      return msg::CommandMode::Hover;
    default:
      return msg::CommandMode::Land;
  }
}

}  // namespace leader
}  // namespace tandem
