// The leader firmware ELF under simavr, paced to the wall clock and bridged to the
// leader proxy's pty: UART0 at the firmware's 115200 8N1 (simavr times every byte, so
// the line runs at the real baud rate), bit errors both ways, kernel-console noise
// bursts towards the AVR, and the operator's part (mission parameters, then
// MissionControl Start, once NavState flows) as `tandem param` would do it. A thread.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tandem/messages.hpp"
#include "tandem/sitl/status.hpp"

namespace tandem::sitl {

struct AvrBridgeOptions {
  std::string elf;
  int pty_master = -1;  // not owned
  std::vector<msg::ParamSet> mission;
  double ber = 0;
  uint64_t seed = 1;
};

struct AvrSnapshot {
  LinkCounters link;
  std::string mission_state = "-";
  bool flying_figure = false;  // MissionState::Fly
  bool started = false;        // Start acknowledged
  uint64_t noise_bytes = 0;
  double lag_max_ms = 0;  // simulated time behind the wall clock, worst case
  double cpu_s = 0;
  std::string error;        // the firmware crashed or stopped
  std::string transitions;  // "Ready@1.2 FlatTrim@1.8 ...": the mission states, run time
};

class AvrBridge {
 public:
  explicit AvrBridge(AvrBridgeOptions o);
  ~AvrBridge();
  AvrBridge(const AvrBridge&) = delete;
  AvrBridge& operator=(const AvrBridge&) = delete;

  void start();
  void stop();
  void set_console_noise(bool on) { noise_ = on; }
  AvrSnapshot snapshot() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::thread thread_;
  std::atomic<bool> stop_{false}, noise_{false};
};

}  // namespace tandem::sitl
