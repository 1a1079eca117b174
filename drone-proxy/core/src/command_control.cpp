#include "tandem/proxy/command_control.hpp"

#include <algorithm>

#include "tandem/ardrone/at_commands.hpp"
#include "tandem/ardrone/navdata_types.hpp"

namespace tandem::proxy {

namespace st = ardrone::state;
using msg::CommandMode;
using msg::FailsafeCause;
using msg::FailsafeLevel;

const char* to_string(FailsafeLevel l) {
  switch (l) {
    case FailsafeLevel::None:
      return "none";
    case FailsafeLevel::Hover:
      return "hover";
    case FailsafeLevel::Land:
      return "land";
  }
  return "?";
}

const char* to_string(FailsafeCause c) {
  switch (c) {
    case FailsafeCause::None:
      return "none";
    case FailsafeCause::SerialSilence:
      return "serial-silence";
    case FailsafeCause::NavdataStale:
      return "navdata-stale";
    case FailsafeCause::DroneEmergency:
      return "drone-emergency";
    case FailsafeCause::LowBattery:
      return "low-battery";
    case FailsafeCause::ComLost:
      return "com-lost";
    case FailsafeCause::ResetInFlight:
      return "reset-in-flight";
    case FailsafeCause::Commanded:
      return "commanded";
  }
  return "?";
}

const char* to_string(CommandMode m) {
  switch (m) {
    case CommandMode::Hover:
      return "hover";
    case CommandMode::Move:
      return "move";
    case CommandMode::TakeOff:
      return "takeoff";
    case CommandMode::Land:
      return "land";
    case CommandMode::Emergency:
      return "emergency";
    case CommandMode::FlatTrim:
      return "ftrim";
    case CommandMode::ResetEmergency:
      return "reset-emergency";
  }
  return "?";
}

CommandControl::CommandControl(const ProxyConfig& config, uint64_t now_us)
    : config_(config), last_command_us_(now_us), last_navdata_us_(now_us) {}

float CommandControl::clamp(CmdFraction v, double max) const {
  const double f = v.to_double();
  return static_cast<float>(std::clamp(f, -max, max));
}

void CommandControl::update(uint64_t now_us, const std::string& why) {
  FailsafeLevel level = FailsafeLevel::None;
  FailsafeCause cause = FailsafeCause::None;
  if (latch_ != FailsafeCause::None) {
    level = FailsafeLevel::Land;
    cause = latch_;
  } else if (stale_level_ > serial_level_) {
    level = stale_level_;
    cause = FailsafeCause::NavdataStale;
  } else if (serial_level_ != FailsafeLevel::None) {
    level = serial_level_;
    cause = FailsafeCause::SerialSilence;
  }
  if (level == level_ && cause == cause_) return;
  const FailsafeLevel was = level_;
  level_ = level;
  cause_ = cause;
  const std::string text =
      level == FailsafeLevel::None
          ? std::string("failsafe ") + to_string(was) + " ended: " + why
          : std::string("failsafe ") + to_string(level) + " (" + to_string(cause) + "): " + why;
  events_.push_back({now_us, level, cause, text});
}

void CommandControl::latch(uint64_t now_us, FailsafeCause cause, const std::string& why) {
  takeoff_ = false;
  latch_ = cause;
  if (mode_ == CommandMode::Move || mode_ == CommandMode::TakeOff) mode_ = CommandMode::Land;
  roll_ = pitch_ = gaz_ = yaw_ = 0;
  update(now_us, why + "; REF land, take-off only on a new TakeOff Command");
}

bool CommandControl::refuse(const char* why) {
  ++refused_;
  refusal_ = why;
  return false;
}

bool CommandControl::on_command(uint64_t now_us, const msg::Command& c, uint32_t drone_state,
                                bool have_drone_state) {
  const uint64_t silent_ms = (now_us - last_command_us_) / 1000;
  last_command_us_ = now_us;
  ++commands_;
  serial_level_ = FailsafeLevel::None;
  const std::string after = std::string("valid Command (") + to_string(c.mode) + ") after " +
                            std::to_string(silent_ms) + " ms";
  switch (c.mode) {
    case CommandMode::TakeOff:
      if (!have_navdata_ || stale_level_ != FailsafeLevel::None) {
        update(now_us, after);
        return refuse("take-off refused: no fresh navdata");
      }
      if (!takeoff_) flying_seen_ = false;
      takeoff_ = true;
      first_navdata_ = false;
      latch_ = FailsafeCause::None;
      break;
    case CommandMode::Land:
    case CommandMode::Emergency:
    case CommandMode::ResetEmergency:
      if (c.mode != CommandMode::ResetEmergency) {
        takeoff_ = false;
        first_navdata_ = false;  // told to land: nothing to keep flying
      }
      latch_ = FailsafeCause::None;
      break;
    case CommandMode::FlatTrim:
      if (have_drone_state && (drone_state & st::kFlying) != 0) {
        update(now_us, after);
        return refuse("flat trim refused while flying");  // the drone would ignore it
      }
      ftrim_due_ = true;
      break;
    default:
      break;
  }
  update(now_us, after);
  mode_ = c.mode;
  if (c.mode == CommandMode::Move) {
    roll_ = clamp(c.roll, config_.max_roll);
    pitch_ = clamp(c.pitch, config_.max_pitch);
    gaz_ = clamp(c.gaz, config_.max_gaz);
    yaw_ = clamp(c.yaw_rate, config_.max_yaw);
  } else {
    roll_ = pitch_ = gaz_ = yaw_ = 0;
  }
  return true;
}

FailsafeCause CommandControl::landing_cause(uint32_t s) const {
  const auto rose = [&](uint32_t bit) { return (s & bit) != 0 && (prev_state_ & bit) == 0; };
  const bool restarted = (s & st::kNavdataBootstrap) != 0 && configured_seen_;
  if (restarted) return FailsafeCause::ResetInFlight;
  if (rose(st::kEmergency)) return FailsafeCause::DroneEmergency;
  if (rose(st::kComLost)) return FailsafeCause::ComLost;
  if (flying_seen_ && (s & st::kFlying) == 0)
    return (s & st::kLowBattery) != 0 ? FailsafeCause::LowBattery : FailsafeCause::ResetInFlight;
  return FailsafeCause::None;
}

void CommandControl::on_navdata(uint64_t now_us, uint32_t s, uint32_t ctrl_state) {
  last_navdata_us_ = now_us;
  have_navdata_ = true;
  // Decided on the first packet that tells: a Flying flag without a demo option (bootstrap
  // navdata) does not say whether the drone flies under its own control yet.
  if (first_navdata_ && (ctrl_state != 0 || (s & st::kFlying) == 0)) {
    first_navdata_ = false;
    const auto major = static_cast<ardrone::CtrlMajor>(ctrl_state >> 16);
    const bool own_flight =
        major == ardrone::CtrlMajor::Flying || major == ardrone::CtrlMajor::Hovering;
    if ((s & st::kFlying) != 0 && (s & (st::kEmergency | st::kComLost)) == 0 && own_flight &&
        !takeoff_ && latch_ == FailsafeCause::None) {
      takeoff_ = true;
      flying_seen_ = true;
      mode_ = CommandMode::Hover;
      adopted_ = true;
    }
  }
  if (takeoff_) {
    const FailsafeCause why = landing_cause(s);
    if (why != FailsafeCause::None) {
      latch(
          now_us, why,
          std::string("drone landed or restarted without a Land Command (") + to_string(why) + ")");
    } else if ((s & st::kFlying) != 0) {
      flying_seen_ = true;
    }
  }
  if ((s & st::kNavdataBootstrap) == 0)
    configured_seen_ = true;
  else
    configured_seen_ = false;
  prev_state_ = s;
  stale_level_ = FailsafeLevel::None;
  update(now_us, "navdata back");
}

void CommandControl::tick(uint64_t now_us) {
  const uint64_t silent_us = now_us - last_command_us_;
  if (serial_level_ != FailsafeLevel::Land && silent_us >= config_.land_after_ms * 1000ull) {
    takeoff_ = false;
    mode_ = CommandMode::Land;
    roll_ = pitch_ = gaz_ = yaw_ = 0;
    serial_level_ = FailsafeLevel::Land;
    update(now_us, "no valid Command for " + std::to_string(silent_us / 1000) + " ms (limit " +
                       std::to_string(config_.land_after_ms) + " ms)");
  } else if (serial_level_ == FailsafeLevel::None &&
             silent_us >= config_.hover_after_ms * 1000ull) {
    if (mode_ == CommandMode::Move) mode_ = CommandMode::Hover;
    roll_ = pitch_ = gaz_ = yaw_ = 0;
    serial_level_ = FailsafeLevel::Hover;
    update(now_us, "no valid Command for " + std::to_string(silent_us / 1000) + " ms (limit " +
                       std::to_string(config_.hover_after_ms) + " ms)");
  }
  const uint64_t quiet_us = now_us - last_navdata_us_;
  const std::string quiet = "no navdata for " + std::to_string(quiet_us / 1000) + " ms";
  if (stale_level_ != FailsafeLevel::Land && quiet_us >= config_.navdata_land_ms * 1000ull) {
    stale_level_ = FailsafeLevel::Land;
    if (takeoff_) {
      latch(now_us, FailsafeCause::NavdataStale, quiet);
    } else {
      update(now_us, quiet);
    }
  } else if (stale_level_ == FailsafeLevel::None &&
             quiet_us >= config_.navdata_hover_ms * 1000ull) {
    stale_level_ = FailsafeLevel::Hover;
    update(now_us, quiet + "; REF withheld, PCMD hover");
  }
}

DroneCommand CommandControl::current(uint32_t drone_state) const {
  DroneCommand d;
  const bool emergency_shown = (drone_state & st::kEmergency) != 0;
  bool emergency_bit = false;
  // Emergency commands go through every failsafe but serial silence (no live Commands).
  if (serial_level_ == FailsafeLevel::None) {
    if (mode_ == CommandMode::Emergency) emergency_bit = !emergency_shown;
    if (mode_ == CommandMode::ResetEmergency) emergency_bit = emergency_shown;
  }
  d.ref = ardrone::ref_bits(takeoff_, emergency_bit);
  d.send_ref = !first_navdata_ && !(takeoff_ && stale_level_ != FailsafeLevel::None);
  if (level_ == FailsafeLevel::None && mode_ == CommandMode::Move) {
    d.pcmd_flag = ardrone::kPcmdProgressive;
    d.roll = roll_;
    d.pitch = pitch_;
    d.gaz = gaz_;
    d.yaw = yaw_;
  }
  return d;
}

bool CommandControl::take_adopted_flying() {
  const bool a = adopted_;
  adopted_ = false;
  return a;
}

bool CommandControl::take_flat_trim() {
  const bool f = ftrim_due_;
  ftrim_due_ = false;
  return f;
}

std::vector<FailsafeEvent> CommandControl::take_events() {
  std::vector<FailsafeEvent> out;
  out.swap(events_);
  return out;
}

uint64_t CommandControl::next_deadline_us() const {
  uint64_t d = UINT64_MAX;
  if (serial_level_ == FailsafeLevel::None) d = last_command_us_ + config_.hover_after_ms * 1000ull;
  if (serial_level_ == FailsafeLevel::Hover) d = last_command_us_ + config_.land_after_ms * 1000ull;
  if (stale_level_ == FailsafeLevel::None)
    d = std::min<uint64_t>(d, last_navdata_us_ + config_.navdata_hover_ms * 1000ull);
  if (stale_level_ == FailsafeLevel::Hover)
    d = std::min<uint64_t>(d, last_navdata_us_ + config_.navdata_land_ms * 1000ull);
  return d;
}

}  // namespace tandem::proxy
