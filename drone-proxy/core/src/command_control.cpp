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
    : config_(config), last_command_us_(now_us) {}

float CommandControl::clamp(CmdFraction v, double max) const {
  const double f = v.to_double();
  return static_cast<float>(std::clamp(f, -max, max));
}

void CommandControl::transition(uint64_t now_us, FailsafeLevel level, FailsafeCause cause,
                                const std::string& text) {
  level_ = level;
  cause_ = cause;
  events_.push_back({now_us, level, cause, text});
}

bool CommandControl::on_command(uint64_t now_us, const msg::Command& c, uint32_t drone_state,
                                bool have_drone_state) {
  const uint64_t silent_ms = (now_us - last_command_us_) / 1000;
  last_command_us_ = now_us;
  ++commands_;
  if (level_ != FailsafeLevel::None) {
    transition(now_us, FailsafeLevel::None, FailsafeCause::None,
               std::string("failsafe ") + to_string(level_) + " ended: valid Command (" +
                   to_string(c.mode) + ") after " + std::to_string(silent_ms) + " ms");
  }
  switch (c.mode) {
    case CommandMode::TakeOff:
      takeoff_ = true;
      break;
    case CommandMode::Land:
    case CommandMode::Emergency:
      takeoff_ = false;
      break;
    case CommandMode::FlatTrim:
      if (have_drone_state && (drone_state & st::kFlying) != 0) {
        ++refused_;
        return false;  // the drone would ignore it; flat trim is for the ground only
      }
      ftrim_due_ = true;
      break;
    default:
      break;
  }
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

void CommandControl::tick(uint64_t now_us) {
  const uint64_t silent_us = now_us - last_command_us_;
  if (level_ != FailsafeLevel::Land && silent_us >= config_.land_after_ms * 1000ull) {
    takeoff_ = false;
    mode_ = CommandMode::Land;
    roll_ = pitch_ = gaz_ = yaw_ = 0;
    transition(now_us, FailsafeLevel::Land, FailsafeCause::SerialSilence,
               "failsafe land: no valid Command for " + std::to_string(silent_us / 1000) +
                   " ms (limit " + std::to_string(config_.land_after_ms) + " ms)");
  } else if (level_ == FailsafeLevel::None && silent_us >= config_.hover_after_ms * 1000ull) {
    if (mode_ == CommandMode::Move) mode_ = CommandMode::Hover;
    roll_ = pitch_ = gaz_ = yaw_ = 0;
    transition(now_us, FailsafeLevel::Hover, FailsafeCause::SerialSilence,
               "failsafe hover: no valid Command for " + std::to_string(silent_us / 1000) +
                   " ms (limit " + std::to_string(config_.hover_after_ms) + " ms)");
  }
}

DroneCommand CommandControl::current(uint32_t drone_state) const {
  DroneCommand d;
  const bool emergency_shown = (drone_state & st::kEmergency) != 0;
  bool emergency_bit = false;
  if (level_ == FailsafeLevel::None) {
    if (mode_ == CommandMode::Emergency) emergency_bit = !emergency_shown;
    if (mode_ == CommandMode::ResetEmergency) emergency_bit = emergency_shown;
  }
  d.ref = ardrone::ref_bits(takeoff_, emergency_bit);
  if (level_ == FailsafeLevel::None && mode_ == CommandMode::Move) {
    d.pcmd_flag = ardrone::kPcmdProgressive;
    d.roll = roll_;
    d.pitch = pitch_;
    d.gaz = gaz_;
    d.yaw = yaw_;
  }
  return d;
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
  if (level_ == FailsafeLevel::None) return last_command_us_ + config_.hover_after_ms * 1000ull;
  if (level_ == FailsafeLevel::Hover) return last_command_us_ + config_.land_after_ms * 1000ull;
  return UINT64_MAX;
}

}  // namespace tandem::proxy
