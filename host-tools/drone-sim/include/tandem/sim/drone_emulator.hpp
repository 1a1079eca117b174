// The AR.Drone as its UDP clients see it: Parrot's control program (program.elf) in
// front of the one dynamics model (tandem::sim::DroneModel). Pure and time-driven:
// AT datagrams in, navdata datagrams out, at times the caller passes in (seconds of
// simulated time), so it runs in real time behind sockets (`tandem drone-sim`) or
// in-process in simulated time (closed-loop simulation, tests).
//
// What it reproduces (docs/emulator.md):
// - AT: `AT*NAME=seq,...\r`, several per datagram; a command whose sequence number is
//   not above the last accepted one is dropped, except seq 1, which resets the counter.
//   REF (bit 9 take-off/land, bit 8 emergency toggle), PCMD/PCMD_MAG (flag bit 0: use
//   the values, else hover), FTRIM, CONFIG (+ CONFIG_IDS: a 2.0 ignores a CONFIG outside
//   the common category unless CONFIG_IDS came just before), CTRL (5 or 0 clears the
//   command-ACK bit), COMWDG; LED/ANIM/CALIB/PMODE/MISC accepted and ignored.
// - navdata: streaming starts when a datagram arrives on the navdata port (wake-up),
//   to its sender. Bootstrap (state bit 11, no options) at 15 Hz until
//   general:navdata_demo is set; then demo (15 Hz, the options of
//   general:navdata_options, default demo + vision_detect) or full (200 Hz, every
//   modelled option); checksum always correct.
// - watchdogs: no accepted AT command for 50 ms sets the com-watchdog bit (30); cleared
//   by the next command. For 2 s: com-lost bit (13), the drone lands, and navdata stops
//   until the next wake-up.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "tandem/ardrone/at_commands.hpp"
#include "tandem/sim/drone_model.hpp"

namespace tandem::sim {

struct EmulatorConfig {
  int drone_version = 2;  // 1: AR.Drone 1.0 (no multiconfig), 2: AR.Drone 2.0
  uint64_t seed = 1;
  DroneModelConfig model;
  double com_watchdog_s = 0.050;
  double com_lost_s = 2.0;
  double bootstrap_period_s = 1.0 / 15;
  double demo_period_s = 1.0 / 15;
  double full_period_s = 1.0 / 200;
};

struct EmulatorStats {
  uint32_t at_datagrams = 0;
  uint32_t commands = 0;        // accepted
  uint32_t seq_rejected = 0;    // not above the last sequence number
  uint32_t malformed = 0;       // unparsable commands
  uint32_t unknown = 0;         // accepted but not modelled (LED, ANIM, ...)
  uint32_t config_ignored = 0;  // 2.0: CONFIG outside the common category without CONFIG_IDS
  uint32_t config_invalid = 0;  // a value that is not a number in range (kept the old one)
  uint32_t navdata_sent = 0;
  uint32_t wakeups = 0;
  uint32_t com_lost_events = 0;
  uint32_t flat_trims = 0;  // AT*FTRIM applied (on the ground; ignored in flight)
};

class DroneEmulator {
 public:
  explicit DroneEmulator(const EmulatorConfig& config = {});

  // Advances to `t_s` (never backwards): steps the model and appends every navdata
  // datagram due until then to `out`. Call it before feeding input stamped `t_s`.
  void advance(double t_s, std::vector<std::vector<uint8_t>>* out);
  // A datagram on the navdata port: starts (or restarts) streaming to its sender.
  void on_navdata_request(double t_s, const uint8_t* data, size_t len);
  // A datagram on the AT port.
  void on_at_datagram(double t_s, std::string_view datagram);

  // When advance() next has a navdata packet to emit (+inf when not streaming).
  double next_navdata_s() const;
  double time_s() const { return time_s_; }
  bool streaming() const { return streaming_; }
  uint32_t last_state() const { return last_state_; }
  const std::string* config_value(const std::string& key) const;
  const EmulatorStats& stats() const { return stats_; }
  DroneModel& model() { return model_; }
  const DroneModel& model() const { return model_; }

 private:
  void apply(double t_s, const ardrone::AtCommand& c);
  void apply_config(const std::string& key, const std::string& value, bool with_ids);
  void update_watchdogs(double t_s);
  std::vector<uint8_t> make_packet();
  bool demo_mode() const { return navdata_demo_ == 1; }
  double period_s() const;

  EmulatorConfig config_;
  DroneModel model_;
  double time_s_ = 0;
  bool streaming_ = false;
  double next_packet_s_ = 0;
  int navdata_demo_ = -1;  // -1: bootstrap (never configured), 1 demo, 0 full
  uint32_t navdata_options_;
  bool command_ack_ = false;
  bool com_watchdog_ = true;
  bool com_lost_ = false;
  bool stop_streaming_ = false;  // com lost: send one more packet, then stop
  bool had_traffic_ = false;
  double last_command_s_ = 0;
  uint32_t last_seq_ = 0;
  bool ids_pending_ = false;  // the previous command was CONFIG_IDS
  uint32_t sequence_ = 0;
  uint32_t last_state_ = 0;
  std::map<std::string, std::string> config_values_;
  EmulatorStats stats_;
};

}  // namespace tandem::sim
