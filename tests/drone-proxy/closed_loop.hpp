// Test harness: the proxy core and the emulator core wired together in simulated time
// (1 ms steps), with a controller on the serial side that encodes Command frames and
// decodes what the proxy writes. No sockets, no wall clock.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tandem/ardrone/at_commands.hpp"
#include "tandem/link.hpp"
#include "tandem/proxy/proxy_core.hpp"
#include "tandem/sim/drone_emulator.hpp"

namespace tandem::test {

struct Timed {
  uint64_t t_us;
};
struct TimedNav : Timed {
  msg::NavState nav;
};
struct TimedHeartbeat : Timed {
  msg::Heartbeat hb;
};
struct TimedAt : Timed {
  std::string text;
};

class ClosedLoop {
 public:
  explicit ClosedLoop(const proxy::ProxyConfig& pc = {}, const sim::EmulatorConfig& ec = {})
      : proxy_(pc, 0), emu_(std::make_unique<sim::DroneEmulator>(ec)), emu_config_(ec) {}

  // Runs `seconds` of simulated time; with `command` set, the controller sends it every
  // `period_ms` (the leader firmware sends at 50 Hz).
  void run(double seconds, const msg::Command* command = nullptr, int period_ms = 20) {
    const uint64_t end = t_us_ + static_cast<uint64_t>(seconds * 1e6 + 0.5);
    while (t_us_ < end) {
      t_us_ += 1000;
      if (command && t_us_ >= next_cmd_us_) {
        send(*command);
        next_cmd_us_ = t_us_ + static_cast<uint64_t>(period_ms) * 1000;
      }
      step();
    }
  }
  void send(const msg::Command& c) {
    uint8_t buf[frame::kMaxEncoded];
    const uint8_t n = tx_.encode(c, buf, sizeof buf);
    proxy_.on_serial_bytes(t_us_, buf, n);
    last_cmd_us_ = t_us_;
  }
  void send_bytes(const uint8_t* p, size_t n) { proxy_.on_serial_bytes(t_us_, p, n); }
  // Power-cycles the emulated drone (its navdata sequence and state restart).
  void restart_drone() { emu_ = std::make_unique<sim::DroneEmulator>(emu_config_); }
  void set_drone_reachable(bool r) { drone_reachable_ = r; }
  // A new proxy process (a crashed one restarted): it knows nothing of the drone.
  void restart_proxy(const proxy::ProxyConfig& pc = {}) { proxy_ = proxy::ProxyCore(pc, t_us_); }
  // Only the AT direction lost (navdata still arrives): the drone's com watchdog fires.
  void set_at_reachable(bool r) { at_reachable_ = r; }

  proxy::ProxyCore& proxy() { return proxy_; }
  sim::DroneEmulator& drone() { return *emu_; }
  uint64_t now_us() const { return t_us_; }
  uint64_t last_command_us() const { return last_cmd_us_; }
  std::vector<TimedNav> navs;
  std::vector<TimedHeartbeat> heartbeats;
  std::vector<TimedAt> at;
  std::vector<std::string> texts;
  size_t navdata_packets = 0;

 private:
  void step() {
    const double t = static_cast<double>(t_us_) / 1e6;
    std::vector<std::vector<uint8_t>> packets;
    emu_->advance(t, &packets);
    for (const auto& p : packets) {
      ++navdata_packets;
      if (drone_reachable_) proxy_.on_navdata_datagram(t_us_, p.data(), p.size());
    }
    proxy_.tick(t_us_);
    if (proxy_.take_wake_request() && drone_reachable_) {
      const uint8_t wake[4] = {1, 0, 0, 0};
      emu_->on_navdata_request(t, wake, 4);
    }
    std::string d;
    while (proxy_.take_at_datagram(&d)) {
      at.push_back({{t_us_}, d});
      if (drone_reachable_ && at_reachable_) emu_->on_at_datagram(t, d);
    }
    size_t n = 0;
    while (const uint8_t* p = proxy_.serial_out().peek(&n)) {
      for (size_t i = 0; i < n; ++i)
        decode(p[i]);
      proxy_.serial_out().consume(n, nullptr);
    }
  }
  void decode(uint8_t byte) {
    if (!rx_.push(byte)) return;
    if (rx_.id() == static_cast<uint8_t>(msg::MsgId::NavState)) {
      msg::NavState n;
      if (rx_.decode(n)) navs.push_back({{t_us_}, n});
    } else if (rx_.id() == static_cast<uint8_t>(msg::MsgId::Heartbeat)) {
      msg::Heartbeat h;
      if (rx_.decode(h)) heartbeats.push_back({{t_us_}, h});
    } else if (rx_.id() == static_cast<uint8_t>(msg::MsgId::Text)) {
      msg::Text x;
      if (rx_.decode(x)) texts.emplace_back(x.text.chars, x.text.len);
    }
  }

  proxy::ProxyCore proxy_;
  std::unique_ptr<sim::DroneEmulator> emu_;
  sim::EmulatorConfig emu_config_;
  uint64_t t_us_ = 0;
  uint64_t next_cmd_us_ = 0;
  uint64_t last_cmd_us_ = 0;
  bool drone_reachable_ = true;
  bool at_reachable_ = true;
  Sender tx_;
  Receiver rx_;
};

inline msg::Command command(msg::CommandMode mode, double roll = 0, double pitch = 0,
                            double gaz = 0, double yaw = 0) {
  msg::Command c;
  c.mode = mode;
  c.roll = CmdFraction::from_double(roll);
  c.pitch = CmdFraction::from_double(pitch);
  c.gaz = CmdFraction::from_double(gaz);
  c.yaw_rate = CmdFraction::from_double(yaw);
  return c;
}

// A loop whose drone flies: flat trim on the ground (1 s), then take-off (4 s). Throws
// if the drone is not flying by then.
inline ClosedLoop flying_loop(const proxy::ProxyConfig& pc = {}) {
  ClosedLoop loop(pc);
  const auto trim = command(msg::CommandMode::FlatTrim);
  loop.run(1.0, &trim);
  const auto up = command(msg::CommandMode::TakeOff);
  loop.run(4.0, &up);
  if (loop.drone().model().truth().phase != sim::FlightPhase::Flying) {
    throw std::runtime_error("flying_loop: the drone is not flying 4 s after take-off");
  }
  return loop;
}

}  // namespace tandem::test
