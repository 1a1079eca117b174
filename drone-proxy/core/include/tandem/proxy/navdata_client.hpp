// The proxy's navdata client, as a clock-driven state machine without sockets:
//
//   Waking ──first packet──▶ Configuring ──all settings ACKed──▶ Streaming
//     ▲                          │                                  │
//     └──── no accepted packet for navdata_timeout_ms, com-lost ────┘
//
// Waking repeats the wake-up datagram (01 00 00 00 to the drone's navdata port, from
// the port we listen on). Configuring walks the settings one at a time: AT*CONFIG
// (+ CONFIG_IDS where the 2.0 needs it), wait for state bit 6 (command ACK), AT*CTRL
// 5,0, wait for bit 6 to clear; general:navdata_demo first, which leaves bootstrap.
// Every datagram is parsed completely (navdata_parser.hpp); accepted packets must have
// a sequence number above the last accepted one, except that tracking restarts when
// the com-watchdog bit shows, on a bootstrap packet, and after a re-handshake. The
// drone clock of the time option is unwrapped (it wraps every 2048 s).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "tandem/ardrone/navdata_parser.hpp"
#include "tandem/proxy/at_request.hpp"
#include "tandem/proxy/proxy_config.hpp"

namespace tandem::proxy {

enum class LinkState { Waking, Configuring, Streaming };
const char* to_string(LinkState s);

struct NavdataStats {
  uint32_t datagrams = 0;
  uint32_t accepted = 0;
  uint32_t rejected = 0;                // parse errors, all causes
  uint32_t rejected_by_cause[12] = {};  // indexed by NavdataError
  uint32_t stale = 0;                   // sequence not above the last accepted one
  uint32_t handshakes = 0;              // times the client (re)started waking the drone
  uint32_t comwdg = 0;                  // packets showing the com-watchdog bit
};

// One accepted packet, with its reception time and the unwrapped drone clock.
struct AcceptedNavdata {
  uint64_t rx_us = 0;
  uint64_t drone_time_us = 0;  // unwrapped; valid if has_drone_time
  bool has_drone_time = false;
  const ardrone::NavdataPacket* packet = nullptr;  // valid until the next datagram
};

class NavdataClient {
 public:
  NavdataClient(const ProxyConfig& config, uint64_t now_us);

  // Feeds one datagram from the drone's navdata port. Returns the accepted packet, or
  // nullptr if it was rejected or stale.
  const AcceptedNavdata* on_datagram(uint64_t now_us, const uint8_t* data, size_t len);
  // Runs the timers (wake-up repeats, ACK timeouts, stream loss).
  void tick(uint64_t now_us);

  // Whether the runtime must send the wake-up datagram now (cleared by the call).
  bool take_wake_request();
  // One-shot AT commands for the next AT datagram (drained by the call).
  std::vector<AtRequest> take_at_requests();
  // Log lines (drained by the call).
  std::vector<std::string> take_log();

  LinkState state() const { return state_; }
  uint32_t last_drone_state() const { return last_state_; }
  bool has_drone_state() const { return have_state_; }
  const NavdataStats& stats() const { return stats_; }
  uint64_t next_deadline_us() const;
  static constexpr uint8_t kWakeDatagram[4] = {1, 0, 0, 0};

 private:
  struct Step {
    std::string key, value;
    bool with_ids;
  };
  enum class StepPhase { SendConfig, WaitAck, SendCtrl, WaitAckClear };

  void restart(uint64_t now_us, const std::string& why);
  void begin_configuring(uint64_t now_us);
  void advance_handshake(uint64_t now_us, uint32_t state);
  void send_step(uint64_t now_us);
  void log(const std::string& line) { log_.push_back(line); }

  ProxyConfig config_;
  LinkState state_ = LinkState::Waking;
  std::vector<Step> steps_;
  size_t step_ = 0;
  StepPhase phase_ = StepPhase::SendConfig;
  bool pre_clear_ = false;  // clearing a stale ACK before the first step
  uint64_t phase_since_us_ = 0;
  uint64_t last_wake_us_ = 0;
  bool wake_pending_ = true;
  uint64_t last_accept_us_ = 0;
  bool have_seq_ = false;
  uint32_t last_seq_ = 0;
  bool have_state_ = false;
  uint32_t last_state_ = 0;
  bool have_time_ = false;
  uint64_t last_time_mod_us_ = 0;
  uint64_t unwrapped_time_us_ = 0;
  std::vector<AtRequest> at_;
  std::vector<std::string> log_;
  ardrone::NavdataPacket packet_;
  AcceptedNavdata accepted_;
  NavdataStats stats_;
};

}  // namespace tandem::proxy
