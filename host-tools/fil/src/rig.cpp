#include "tandem/leader_fil/rig.hpp"

#include <cmath>
#include <stdexcept>

#include "tandem/ardrone/navstate_conversion.hpp"

namespace tandem::leader_fil {

void FirmwareFrame::to_firmware(double x_m, double y_m, double* x_mm, double* y_mm) const {
  const double dx = (x_m - x0_m) * 1000, dy = (y_m - y0_m) * 1000;
  const double c = std::cos(yaw0_rad), s = std::sin(yaw0_rad);
  *x_mm = c * dx + s * dy;
  *y_mm = -s * dx + c * dy;
}

Rig::Rig(const RigOptions& options)
    : options_(options), sim_(options.elf), drone_(options.drone, options.seed) {
  sim_.on_uart_tx([this](uint8_t b) { on_tx(b); });
  if (options.timing_pins) {
    sim_.on_pin_change('B', 0, [this](bool high, uint64_t cycle) {
      if (high) {
        decode_high_since_ = cycle;
      } else {
        decode_acc_ += cycle - decode_high_since_;
      }
    });
    sim_.on_pin_change('B', 1, [this](bool high, uint64_t cycle) {
      if (high) {
        control_high_since_ = cycle;
      } else {
        steps.push_back({decode_acc_, cycle - control_high_since_});
        decode_acc_ = 0;
      }
    });
  }
  next_nav_s_ = 0.02;  // the drone's first navdata shortly after the MCU boots
}

Truth Rig::truth() const {
  const sim::TrueState& t = drone_.truth();
  return {t.x_m, t.y_m, t.altitude_m, t.yaw_rad, t.phase};
}

void Rig::on_tx(uint8_t b) {
  ++tx_bytes;
  if (!rx_.push(b)) return;
  const double t = sim_.time_s();
  const Truth tr = truth();
  switch (static_cast<msg::MsgId>(rx_.id())) {
    case msg::MsgId::Command: {
      msg::Command c;
      if (!rx_.decode(c)) break;
      commands.push_back({t, c, tr});
      apply_command(c, latch_, drone_);
      break;
    }
    case msg::MsgId::TrajectoryStatus: {
      msg::TrajectoryStatus s;
      if (rx_.decode(s)) statuses.push_back({t, s, tr});
      break;
    }
    case msg::MsgId::Heartbeat: {
      msg::Heartbeat h;
      if (rx_.decode(h)) heartbeats.push_back({t, h, tr});
      break;
    }
    case msg::MsgId::ParamValue: {
      msg::ParamValue v;
      if (rx_.decode(v)) param_values.push_back({t, v, tr});
      break;
    }
    case msg::MsgId::Ack: {
      msg::Ack a;
      if (!rx_.decode(a)) break;
      acks.push_back({t, a, tr});
      // A started mission: the firmware has just made this its world frame.
      if (a.acked_id == static_cast<uint8_t>(msg::MsgId::MissionControl) &&
          a.status == msg::AckStatus::Ok && start_seq_ && a.acked_seq == *start_seq_) {
        frame = FirmwareFrame{tr.x_m, tr.y_m, last_nav_yaw_rad_};
        start_seq_.reset();
      }
      break;
    }
    case msg::MsgId::Text: {
      msg::Text m;
      if (rx_.decode(m)) texts.push_back({t, std::string(m.text.chars, m.text.len), tr});
      break;
    }
    default:
      break;
  }
}

void Rig::start_mission() {
  msg::MissionControl m;
  m.action = msg::MissionAction::Start;
  start_seq_ = host_tx_.next_seq();
  send(m);
}

void Rig::send_navstate() {
  if (!replay_.empty()) {
    while (replay_next_ < replay_.size() && replay_[replay_next_].t_s <= time_s_ + 1e-9) {
      sim_.uart_send(replay_[replay_next_].bytes);
      ++replay_next_;
    }
    return;
  }
  const sim::DroneTelemetry t = drone_.telemetry();
  const uint32_t seq = nav_seq_++;
  if (!navdata_on_) return;
  msg::NavState n;
  if (!ardrone::to_navstate(t.state_bits, seq, t.demo, static_cast<uint32_t>(t.drone_time_us),
                            false, &n))
    throw std::runtime_error("drone model produced non-finite telemetry");
  last_nav_yaw_rad_ = n.yaw_mrad.raw() / 1000.0;
  uint8_t buf[frame::kMaxEncoded];
  const uint8_t len = drone_tx_.encode(n, buf, sizeof buf);
  SentFrame f{time_s_, std::vector<uint8_t>(buf, buf + len), true, truth()};
  if (filter_) f.intact = filter_(f.bytes);
  sim_.uart_send(f.bytes);
  sent_.push_back(std::move(f));
}

void Rig::step(double dt) {
  const uint64_t target = static_cast<uint64_t>(std::llround((time_s_ + dt) * sim_.frequency()));
  if (target > cycle_base_ + sim_.cycle()) {
    const avrsim::RunState st = sim_.run_cycles(target - cycle_base_ - sim_.cycle());
    if (st == avrsim::RunState::Crashed) throw std::runtime_error("firmware crashed under simavr");
    if (st == avrsim::RunState::Done) throw std::runtime_error("firmware stopped (sleep, cli)");
  }
  drone_.step(dt);
  time_s_ += dt;
}

void Rig::run(double seconds) {
  const double end = time_s_ + seconds;
  while (time_s_ < end - 1e-12) {
    if (time_s_ >= next_nav_s_ - 1e-12) {
      send_navstate();
      next_nav_s_ += 1.0 / options_.navdata_hz;
    }
    const double dt = std::min({options_.step_s, next_nav_s_ - time_s_, end - time_s_});
    step(std::max(dt, 1e-6));
  }
}

bool Rig::run_until(const std::function<bool()>& done, double max_s) {
  const double end = time_s_ + max_s;
  while (time_s_ < end) {
    if (done()) return true;
    run(options_.step_s);
  }
  return done();
}

std::optional<double> Rig::text_time(const std::string& text, double after_s) const {
  for (const auto& t : texts)
    if (t.t_s >= after_s && t.msg == text) return t.t_s;
  return std::nullopt;
}

bool Rig::commanded(msg::CommandMode mode, double after_s) const {
  for (const auto& c : commands)
    if (c.t_s >= after_s && c.msg.mode == mode) return true;
  return false;
}

uint16_t Rig::rx_errors() const {
  return rx_.errors();
}

}  // namespace tandem::leader_fil
