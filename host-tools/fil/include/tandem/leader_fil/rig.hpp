// Firmware in the loop: the real leader ELF under simavr, talking over UART0 to the
// AR.Drone model. The model is stepped in lock-step with the AVR's simulated clock; its
// telemetry becomes NavState exactly as the drone proxy will make it
// (ardrone::to_navstate), framed with tandem::Sender at the drone's navdata rate; the
// firmware's Command frames are applied to the model through apply_command(). Everything
// the firmware sends is decoded and kept with its simulated time, together with the
// model's true state, for the tests' assertions.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tandem/avrsim/simulator.hpp"
#include "tandem/leader_fil/command_mapping.hpp"
#include "tandem/link.hpp"
#include "tandem/sim/drone_model.hpp"

namespace tandem::leader_fil {

struct RigOptions {
  std::string elf;
  double navdata_hz = 15.0;  // the AR.Drone's demo navdata rate
  sim::DroneModelConfig drone;
  uint64_t seed = 1;
  double step_s = 0.001;     // lock-step granularity (commands reach the model within it)
  bool timing_pins = false;  // record the firmware's PB0/PB1 timing pins
};

// A true state of the model, in the model's world frame.
struct Truth {
  double x_m = 0, y_m = 0, alt_m = 0, yaw_rad = 0;
  sim::FlightPhase phase = sim::FlightPhase::Landed;
};

template <typename M>
struct Received {
  double t_s;  // simulated time the frame's last byte left the firmware
  M msg;
  Truth truth;  // the model at that time
};

// The world frame the firmware fixed at mission start (odometry reset): the model's
// true position then, and the yaw the drone reported then.
struct FirmwareFrame {
  double x0_m = 0, y0_m = 0, yaw0_rad = 0;
  // Model world -> the firmware's world (mm), with the drone's clockwise-positive yaw.
  void to_firmware(double x_m, double y_m, double* x_mm, double* y_mm) const;
};

// One control step measured on the timing pins: the decoding of the NavState frame
// (PB0 high, summed over its bytes) plus the control step (PB1 high).
struct StepCycles {
  uint64_t decode = 0;
  uint64_t control = 0;
  uint64_t total() const { return decode + control; }
};

class Rig {
 public:
  explicit Rig(const RigOptions& options);

  // Host -> firmware frame, sent now (after any queued bytes).
  template <typename M>
  void send(const M& m) {
    uint8_t buf[frame::kMaxEncoded];
    const uint8_t n = host_tx_.encode(m, buf, sizeof buf);
    sim_.uart_send(buf, n);
  }
  void send_bytes(const std::vector<uint8_t>& b) { sim_.uart_send(b); }
  // Sends MissionControl Start; its Ack (Ok) records the firmware's world frame.
  void start_mission();

  // Runs AVR and model for `seconds` of simulated time.
  void run(double seconds);
  // Runs until `done()` (checked every step) or `max_s`; returns whether done() held.
  bool run_until(const std::function<bool()>& done, double max_s);

  // Navdata from the drone: on/off (a dead link), and an optional filter that may corrupt
  // each outgoing NavState frame's bytes; it returns false for a frame it corrupted.
  void set_navdata(bool on) { navdata_on_ = on; }
  void set_navdata_filter(std::function<bool(std::vector<uint8_t>&)> f) { filter_ = std::move(f); }
  // Navdata recorded so far (each NavState frame as sent, and whether it was intact).
  struct SentFrame {
    double t_s;
    std::vector<uint8_t> bytes;
    bool intact;
    Truth truth;  // the model when this navdata was taken
  };
  const std::vector<SentFrame>& sent_navdata() const { return sent_; }
  // Replays pre-recorded frames instead of the model's telemetry (open loop).
  void replay(std::vector<SentFrame> frames) { replay_ = std::move(frames); }

  avrsim::Simulator& sim() { return sim_; }
  sim::DroneModel& drone() { return drone_; }
  double time_s() const { return time_s_; }
  Truth truth() const;
  const ProxyLatch& latch() const { return latch_; }

  // Everything the firmware sent, decoded.
  std::vector<Received<msg::Command>> commands;
  std::vector<Received<msg::TrajectoryStatus>> statuses;
  std::vector<Received<msg::Heartbeat>> heartbeats;
  std::vector<Received<msg::ParamValue>> param_values;
  std::vector<Received<msg::Ack>> acks;
  std::vector<Received<std::string>> texts;
  uint64_t tx_bytes = 0;
  // Frames from the firmware that failed to decode (must stay 0).
  uint16_t rx_errors() const;
  std::optional<FirmwareFrame> frame;  // set by the Ack of a MissionControl Start
  std::vector<StepCycles> steps;       // with timing_pins

  // Time (s) of the first Text equal to `text` after `after_s`, if any.
  std::optional<double> text_time(const std::string& text, double after_s = 0) const;
  // Whether the firmware sent a Command of this mode after `after_s`.
  bool commanded(msg::CommandMode mode, double after_s = 0) const;

 private:
  void step(double dt);
  void send_navstate();
  void on_tx(uint8_t b);

  RigOptions options_;
  avrsim::Simulator sim_;
  sim::DroneModel drone_;
  ProxyLatch latch_;
  Sender drone_tx_;  // the proxy's sender (NavState)
  Sender host_tx_;   // the host tool's sender
  Receiver rx_;
  double time_s_ = 0;
  double next_nav_s_ = 0;
  uint32_t nav_seq_ = 0;
  double last_nav_yaw_rad_ = 0;
  bool navdata_on_ = true;
  std::function<bool(std::vector<uint8_t>&)> filter_;
  std::vector<SentFrame> sent_;
  std::vector<SentFrame> replay_;
  size_t replay_next_ = 0;
  uint64_t decode_high_since_ = 0, control_high_since_ = 0;
  uint64_t decode_acc_ = 0;
  uint64_t cycle_base_ = 0;  // simulated cycles at time 0
  std::optional<uint8_t> start_seq_;
};

}  // namespace tandem::leader_fil
