// The whole drone-proxy without sockets or clocks: feed it navdata datagrams, serial
// bytes and the time; take AT datagrams, wake-up requests, serial bytes and log lines.
// The runtime (drone-proxy/main.cpp) is a poll loop around it; the closed-loop
// simulation drives it in simulated time.
//
// Per call of tick(now): failsafe timers, handshake timers, one AT datagram every
// at_interval_ms (sooner when a new Command or a one-shot command is waiting) holding
// the one-shots (CONFIG_IDS/CONFIG, CTRL, FTRIM, COMWDG) then REF + PCMD, and a
// Heartbeat every heartbeat_interval_ms and on each failsafe transition.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "tandem/link.hpp"
#include "tandem/proxy/command_control.hpp"
#include "tandem/proxy/navdata_client.hpp"
#include "tandem/proxy/proxy_config.hpp"
#include "tandem/proxy/serial_out_queue.hpp"

namespace tandem::proxy {

struct ProxyStats {
  uint32_t navstate_queued = 0;
  uint32_t navstate_decimated = 0;      // accepted packets not forwarded (rate limit)
  uint32_t navstate_unconvertible = 0;  // no demo option, or non-finite values
  uint32_t at_datagrams = 0;
  uint32_t at_commands = 0;
  uint32_t commands_ok = 0;
  uint32_t heartbeats = 0;
};

class ProxyCore {
 public:
  ProxyCore(const ProxyConfig& config, uint64_t now_us);

  void on_navdata_datagram(uint64_t now_us, const uint8_t* data, size_t len);
  void on_serial_bytes(uint64_t now_us, const uint8_t* data, size_t len);
  void tick(uint64_t now_us);

  // Next AT datagram to send to the drone's AT port (false: none).
  bool take_at_datagram(std::string* out);
  // Whether to send the 4-byte wake-up datagram to the drone's navdata port now.
  bool take_wake_request() { return navdata_.take_wake_request(); }
  SerialOutQueue& serial_out() { return serial_; }
  std::vector<std::string> take_log();
  // When tick() next has something to do (absolute, microseconds).
  uint64_t next_deadline_us() const;

  const NavdataClient& navdata() const { return navdata_; }
  const CommandControl& control() const { return control_; }
  const Receiver& serial_in() const { return receiver_; }
  const ProxyStats& stats() const { return stats_; }
  uint32_t at_sequence() const { return at_seq_; }

 private:
  void forward(const AcceptedNavdata& a);
  void send_heartbeat(uint64_t now_us);
  void send_text(msg::Severity s, const std::string& text);
  void build_at(uint64_t now_us);

  ProxyConfig config_;
  uint64_t start_us_;
  NavdataClient navdata_;
  CommandControl control_;
  Receiver receiver_;
  Sender sender_;
  SerialOutQueue serial_;
  uint32_t at_seq_ = 1;  // seq 1 resets the drone's counter
  uint64_t next_at_us_;
  bool at_urgent_ = false;
  std::vector<AtRequest> pending_;
  std::deque<std::string> at_out_;
  uint64_t next_heartbeat_us_;
  bool have_forwarded_ = false;
  uint64_t next_forward_us_ = 0;  // when the next NavState is due (rate limit)
  uint64_t min_forward_interval_us_ = 0;
  std::vector<std::string> log_;
  ProxyStats stats_;
};

}  // namespace tandem::proxy
