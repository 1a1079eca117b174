// The leader firmware's application, independent of the hardware: bytes in from the
// drone proxy, frames out, parameters through a storage interface, time in ms from the
// caller. The AVR runtime (firmware-leader/avr) is a thin loop around it; the host
// tests drive it directly.
//
// Per NavState (the control step): odometry -> mission state machine -> setpoint of the
// figure at the figure's clock -> tracking controller -> one Command frame. Between
// NavStates, poll() runs the failsafe timers, repeats the Command while NavState is
// missing, and sends TrajectoryStatus (10 Hz), Heartbeat (1 Hz) and one Text line per
// state change.
#pragma once

#include <stdint.h>

#include "tandem/leader/controller.hpp"
#include "tandem/leader/mission.hpp"
#include "tandem/leader/odometry.hpp"
#include "tandem/leader/params.hpp"
#include "tandem/leader/trajectory.hpp"
#include "tandem/leader/waypoint_list.hpp"
#include "tandem/link.hpp"

namespace tandem {
namespace leader {

// Where frames go (the UART's transmit buffer): all of a frame or nothing.
class FrameSink {
 public:
  virtual bool send(const uint8_t* bytes, uint8_t len) = 0;

 protected:
  ~FrameSink() = default;
};

class Leader {
 public:
  // constexpr and all-zero: a global Leader is constant-initialised into .bss, with no
  // constructor code and no initial-value copy in flash. Nothing works before boot().
  constexpr Leader() : params_(Params::Zeroed()) {}

  // Attaches the frame sink and the parameter storage, loads the parameters (defaults
  // if the stored image is invalid) and starts the state machine.
  void boot(ResetCause cause, uint32_t now_ms, FrameSink& out, ParamStorage& storage);
  // One received byte. Returns true when it completed a NavState: call control_step().
  // Other messages (parameters, mission control, waypoints) are handled here.
  bool feed(uint8_t byte, uint32_t now_ms);
  // Odometry, mission, setpoint, control and the Command for the NavState feed() took.
  void control_step(uint32_t now_ms);
  // Failsafe timers, Command repeats, telemetry. Call on every loop pass (>= 100 Hz).
  void poll(uint32_t now_ms);

  const Mission& mission() const { return mission_; }
  const Params& params() const { return params_; }
  const Odometry& odometry() const { return odometry_; }
  const Trajectory& trajectory() const { return trajectory_; }
  const Setpoint& setpoint() const { return setpoint_; }
  uint32_t figure_time_us() const { return figure_us_; }
  uint16_t tx_dropped() const { return tx_dropped_; }
  bool params_from_storage() const { return params_loaded_; }

 private:
  bool on_frame(uint32_t now_ms);  // a valid frame arrived: handle it
  template <typename M>
  void send(const M& m) {
    uint8_t payload[frame::kMaxPayload];
    send_payload(static_cast<uint8_t>(M::kId), payload,
                 msg::encode_payload(m, payload, sizeof payload));
  }
  void send_payload(uint8_t id, const uint8_t* payload, uint8_t len);
  void params_changed();  // refreshes what is derived from the parameters
  void send_command(uint32_t now_ms);
  void send_status();
  void send_heartbeat(uint32_t now_ms);
  // A Text of three flash strings, concatenated.
  void send_text(msg::Severity severity, const char* a, const char* b, const char* c);
  // Whether the `period` parameter elapsed since *last_ms (then *last_ms = now_ms).
  bool due(uint32_t now_ms, uint32_t* last_ms, ParamId period);
  void send_ack(uint8_t id, uint8_t seq, msg::AckStatus status);
  void reply_param(uint8_t index, msg::ParamStatus status);
  void handle_mission_control(msg::MissionAction action, uint8_t seq, uint32_t now_ms);
  msg::AckStatus start_mission(uint32_t now_ms);
  void after_transitions(msg::MissionState before);

  // Small, often used members first: on the AVR a member within 63 bytes of `this` is
  // reached by displacement, one further away costs an address computation per access.
  FrameSink* out_ = nullptr;
  ParamStorage* storage_ = nullptr;
  uint32_t figure_us_ = 0;  // the figure's clock (drone time, paused outside Fly)
  uint32_t last_command_ms_ = 0;
  uint32_t last_status_ms_ = 0;
  uint32_t last_heartbeat_ms_ = 0;
  uint16_t tx_dropped_ = 0;
  uint8_t tx_seq_ = 0;
  bool nav_pending_ = false;
  bool params_loaded_ = false;
  bool boot_text_pending_ = false;
  ControlOutput control_;
  ControlIntegral integral_;  // zero whenever the position loop is not flying
  Mission mission_;
  Params params_;
  ControlScale scale_;  // from params_, refreshed on every parameter change
  msg::NavState nav_;
  Setpoint setpoint_;
  Odometry odometry_;
  Receiver rx_;
  msg::ParamSet rx_param_set_;  // decode buffers (locals would be zero-filled each time)
  msg::Waypoint rx_waypoint_;
  Trajectory trajectory_;
  WaypointList waypoints_;
};

}  // namespace leader
}  // namespace tandem
