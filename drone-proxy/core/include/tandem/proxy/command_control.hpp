// Command frames from the serial side -> what the proxy asks the drone for, with the
// failsafes. Clock-driven and pure.
//
// The drone keeps flying while AT*REF carries the take-off bit, and a landed drone
// takes off whenever it sees it (docs/reliability.md), so that bit is state: only a
// TakeOff Command sets it; Land/Emergency, the land failsafes and every landing the
// proxy did not command clear it. PCMD: Move sends flag 1 with the clamped fractions;
// every other mode flag 0 (the drone's own hover). Emergency holds REF bit 8 until the
// drone reports emergency (the drone toggles on the rising edge); ResetEmergency holds
// it while it does.
//
// Three failsafe sources; the Heartbeat reports the strongest (a latch first):
// - serial silence: no valid Command for hover_after_ms -> hover (flag 0, take-off bit
//   kept); for land_after_ms -> land (bit cleared). A valid Command ends it.
// - navdata stale: no accepted navdata for navdata_hover_ms -> hover, and REF is not
//   sent at all (a drone that restarted meanwhile must not see the take-off bit; a
//   flying one keeps its state); for navdata_land_ms -> REF land. Navdata ends it.
// - take-off latch: the drone landed or restarted without a Land Command (emergency,
//   com lost, battery, bootstrap navdata after a configured stream) or navdata was lost
//   for navdata_land_ms while the bit was set -> land, reported with its cause until a
//   TakeOff (or Land/Emergency/ResetEmergency) Command. A TakeOff with no fresh
//   navdata is refused.
// A proxy (re)started under a drone that already flies (a crashed proxy restarted within
// the drone's 2 s com watchdog): REF is withheld until the first navdata with a demo
// option (or without the Flying flag) decides, or a TakeOff/Land/Emergency Command does.
// A drone flying under its own control (Flying/Hovering, no emergency, no com lost) keeps
// the take-off bit (clearing it would land it: this is no landing the proxy missed), in
// hover until a Command says otherwise; any other state is left as it is (REF land).
// Every transition is logged with its cause.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tandem/messages.hpp"
#include "tandem/proxy/proxy_config.hpp"

namespace tandem::proxy {

// The REF and PCMD words of one cycle.
struct DroneCommand {
  bool send_ref = true;  // false while navdata is stale and the take-off bit is set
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
  // (FlatTrim while flying, TakeOff without fresh navdata; refusal() says why); it
  // still counts as link activity.
  bool on_command(uint64_t now_us, const msg::Command& c, uint32_t drone_state,
                  bool have_drone_state);
  // The state word (and the demo option's ctrl_state, 0 without one) of every accepted
  // navdata packet.
  void on_navdata(uint64_t now_us, uint32_t drone_state, uint32_t ctrl_state = 0);
  // Whether the first navdata found the drone flying and kept it so (cleared by the call).
  bool take_adopted_flying();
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
  const char* refusal() const { return refusal_; }

 private:
  // Recomputes the reported level and cause from the three sources; logs a change.
  void update(uint64_t now_us, const std::string& why);
  void latch(uint64_t now_us, msg::FailsafeCause cause, const std::string& why);
  msg::FailsafeCause landing_cause(uint32_t state) const;
  bool refuse(const char* why);
  float clamp(CmdFraction v, double max) const;

  ProxyConfig config_;
  uint64_t last_command_us_;
  msg::FailsafeLevel level_ = msg::FailsafeLevel::None;  // reported
  msg::FailsafeCause cause_ = msg::FailsafeCause::None;
  msg::FailsafeLevel serial_level_ = msg::FailsafeLevel::None;
  msg::FailsafeLevel stale_level_ = msg::FailsafeLevel::None;
  msg::FailsafeCause latch_ = msg::FailsafeCause::None;
  uint64_t last_navdata_us_;
  bool have_navdata_ = false;
  bool configured_seen_ = false;  // a non-bootstrap packet since the last bootstrap one
  bool flying_seen_ = false;      // the drone reported flying since the bit was set
  uint32_t prev_state_ = 0;
  const char* refusal_ = "";
  msg::CommandMode mode_ = msg::CommandMode::Hover;
  bool takeoff_ = false;
  bool ftrim_due_ = false;
  bool first_navdata_ = true;  // REF withheld until the first navdata shows the drone's state
  bool adopted_ = false;       // reported once by take_adopted_flying()
  float roll_ = 0, pitch_ = 0, gaz_ = 0, yaw_ = 0;
  uint32_t commands_ = 0, refused_ = 0;
  std::vector<FailsafeEvent> events_;
};

}  // namespace tandem::proxy
