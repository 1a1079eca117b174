// Command frames from the serial side -> what the proxy asks the drone for, with the
// failsafe. Clock-driven and pure.
//
// The drone keeps flying while AT*REF carries the take-off bit, so that bit is state:
// TakeOff sets it, Land/Emergency/the land failsafe clear it, Hover/Move leave it.
// PCMD: Move sends flag 1 with the clamped fractions; every other mode flag 0 (the
// drone's own hover). Emergency holds REF bit 8 until the drone reports emergency
// (the drone toggles on the rising edge); ResetEmergency holds it while it does.
//
// Failsafe: no valid Command for hover_after_ms -> hover (flag 0, take-off bit kept);
// for land_after_ms -> land (take-off bit cleared: only a new TakeOff flies again).
// A valid Command ends the failsafe. Every transition is logged with its cause.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tandem/messages.hpp"
#include "tandem/proxy/proxy_config.hpp"

namespace tandem::proxy {

// The REF and PCMD words of one cycle.
struct DroneCommand {
  uint32_t ref = 0;
  int pcmd_flag = 0;
  float roll = 0, pitch = 0, gaz = 0, yaw = 0;
};

struct FailsafeEvent {
  uint64_t at_us = 0;
  msg::FailsafeLevel level = msg::FailsafeLevel::None;
  msg::FailsafeCause cause = msg::FailsafeCause::None;
  std::string text;  // one line, with the cause
};

const char* to_string(msg::FailsafeLevel l);
const char* to_string(msg::FailsafeCause c);
const char* to_string(msg::CommandMode m);

class CommandControl {
 public:
  CommandControl(const ProxyConfig& config, uint64_t now_us);

  // A Command frame that passed the link layer. Returns false if it was refused
  // (FlatTrim while flying); it still counts as link activity.
  bool on_command(uint64_t now_us, const msg::Command& c, uint32_t drone_state,
                  bool have_drone_state);
  // Runs the failsafe timers.
  void tick(uint64_t now_us);

  // REF + PCMD for this cycle, given the drone's last reported state word.
  DroneCommand current(uint32_t drone_state) const;
  // Whether an AT*FTRIM is due (cleared by the call).
  bool take_flat_trim();

  msg::FailsafeLevel failsafe() const { return level_; }
  msg::FailsafeCause failsafe_cause() const { return cause_; }
  std::vector<FailsafeEvent> take_events();
  bool takeoff_bit() const { return takeoff_; }
  msg::CommandMode mode() const { return mode_; }
  uint64_t next_deadline_us() const;
  uint32_t commands() const { return commands_; }
  uint32_t refused() const { return refused_; }

 private:
  void transition(uint64_t now_us, msg::FailsafeLevel level, msg::FailsafeCause cause,
                  const std::string& text);
  float clamp(CmdFraction v, double max) const;

  ProxyConfig config_;
  uint64_t last_command_us_;
  msg::FailsafeLevel level_ = msg::FailsafeLevel::None;
  msg::FailsafeCause cause_ = msg::FailsafeCause::None;
  msg::CommandMode mode_ = msg::CommandMode::Hover;
  bool takeoff_ = false;
  bool ftrim_due_ = false;
  float roll_ = 0, pitch_ = 0, gaz_ = 0, yaw_ = 0;
  uint32_t commands_ = 0, refused_ = 0;
  std::vector<FailsafeEvent> events_;
};

}  // namespace tandem::proxy
