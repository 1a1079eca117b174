#include "tandem/sim/vehicles.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tandem/leader/params.hpp"

namespace tandem::sim::detail {

namespace {
constexpr double kPi = std::numbers::pi;

double wrap_pi(double a) {
  return std::remainder(a, 2 * kPi);
}
}  // namespace

Kinematics kinematics(const TrueState& t, const Kinematics* prev, double dt_s) {
  Kinematics k;
  k.position_m = {t.x_m, t.y_m, t.altitude_m};
  k.velocity_m_s = {t.vx_m_s, t.vy_m_s, t.vz_up_m_s};
  k.roll_rad = t.roll_rad;
  k.pitch_rad = t.pitch_rad;
  k.yaw_rad = t.yaw_rad;
  k.rates_rad_s = {0, 0, t.yaw_rate_rad_s};
  if (prev && dt_s > 0) {
    k.rates_rad_s.x() = (t.roll_rad - prev->roll_rad) / dt_s;
    k.rates_rad_s.y() = (t.pitch_rad - prev->pitch_rad) / dt_s;
  }
  return k;
}

Eigen::Isometry3d world_ned_from_body(const Kinematics& k) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() =
      (AngleAxisd(k.yaw_rad, Vector3d::UnitZ()) * AngleAxisd(k.pitch_rad, Vector3d::UnitY()) *
       AngleAxisd(k.roll_rad, Vector3d::UnitX()))
          .toRotationMatrix();
  p.translation() = Vector3d(k.position_m.x(), k.position_m.y(), -k.position_m.z());
  return p;
}

DroneModelConfig model_config(const Scenario& s) {
  DroneModelConfig c;
  c.velocity_noise_m_s = s.velocity_noise_m_s;
  c.velocity_bias_walk_m_s = s.velocity_bias_walk_m_s;
  c.velocity_bias_max_m_s = s.velocity_bias_max_m_s;
  c.yaw_drift_rad_s = s.yaw_drift_rad_s;
  if (s.velocity_noise_m_s == 0) {
    c.attitude_noise_rad = 0;
    c.altitude_noise_m = 0;
  }
  return c;
}

Gusts::Gusts(double sd, double tau, uint64_t seed)
    : sd_(sd), tau_(tau), state_(seed * 0x9E3779B97F4A7C15ull + 7) {}

double Gusts::normal() {
  // SplitMix64 + Box-Muller: the same stream on every platform.
  auto next = [this] {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  const double u1 = 1.0 - next(), u2 = next();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * kPi * u2);
}

void Gusts::step(double dt) {
  if (sd_ <= 0) return;
  const double a = std::exp(-dt / tau_), b = sd_ * std::sqrt(1 - a * a);
  for (double& w : w_)
    w = a * w + b * normal();
}

std::vector<msg::ParamSet> leader_mission_params(const Scenario& s) {
  using leader::ParamId;
  std::vector<msg::ParamSet> v;
  auto set = [&](ParamId id, double value) {
    msg::ParamSet p;
    p.index = static_cast<uint8_t>(id);
    p.value = static_cast<int32_t>(std::lround(value));
    v.push_back(p);
  };
  set(ParamId::Shape, static_cast<int>(s.shape));
  set(ParamId::AltitudeMm, s.leader_altitude_m * 1000);
  set(ParamId::HoverTimeS, s.leader_hover_time_s);
  set(ParamId::SpeedMmS, s.leader_speed_m_s * 1000);
  set(ParamId::SettleTimeMs, s.leader_settle_s * 1000);
  if (s.leader_cycles > 0) {
    set(s.shape == LeaderShape::Line     ? ParamId::LineCycles
        : s.shape == LeaderShape::Circle ? ParamId::CircleRounds
                                         : ParamId::EightRounds,
        s.leader_cycles);
  }
  return v;
}

Leader::Leader(const Scenario& s, const std::string& elf, uint64_t seed) : s_(s) {
  if (s.leader_mode == LeaderMode::Fixed) {
    // The pattern origin sits 0.12 m above the leader's centre (MarkerPattern::paper()).
    fixed_.altitude_m = s.leader_altitude_m - 0.12;
    fixed_.phase = FlightPhase::Flying;
    return;
  }
  if (elf.empty()) throw std::invalid_argument("the leader firmware ELF is needed (--leader-elf)");
  leader_fil::RigOptions o;
  o.elf = elf;
  o.drone = model_config(s);
  o.seed = seed;
  rig_ = std::make_unique<leader_fil::Rig>(o);
}

void Leader::advance(double dt, double wx, double wy) {
  t_s_ += dt;
  if (!rig_) return;
  rig_->drone().set_wind(wx, wy);
  rig_->run(dt);
  if (started_ || t_s_ < 0.5) return;
  // Link up: the mission's parameters, then start (as `tandem param set` + start would).
  for (const msg::ParamSet& p : leader_mission_params(s_))
    rig_->send(p);
  rig_->run(0.05);
  rig_->start_mission();
  started_ = true;
}

const TrueState& Leader::truth() const {
  return rig_ ? rig_->drone().truth() : fixed_;
}

bool Leader::flying_figure() const {
  if (!rig_) return true;
  return !rig_->statuses.empty() && rig_->statuses.back().msg.state == msg::MissionState::Fly;
}

bool Leader::done() const {
  return rig_ && !rig_->statuses.empty() &&
         rig_->statuses.back().msg.state == msg::MissionState::Done;
}

bool Leader::odometry(double* x, double* y, double* yaw, double* sp_x, double* sp_y) const {
  if (!rig_) {
    *x = *sp_x = fixed_.x_m;
    *y = *sp_y = fixed_.y_m;
    *yaw = fixed_.yaw_rad;
    return true;
  }
  if (!rig_->frame || rig_->statuses.empty()) return false;
  const auto& st = rig_->statuses.back().msg;
  const auto& f = *rig_->frame;
  // Firmware world (mm, its start frame) -> model world (m).
  const double c = std::cos(f.yaw0_rad), s = std::sin(f.yaw0_rad);
  auto to_world = [&](double fx_mm, double fy_mm, double* wx, double* wy) {
    *wx = f.x0_m + (c * fx_mm - s * fy_mm) / 1000;
    *wy = f.y0_m + (s * fx_mm + c * fy_mm) / 1000;
  };
  to_world(st.estimate_x_mm.raw(), st.estimate_y_mm.raw(), x, y);
  to_world(st.setpoint_x_mm.raw(), st.setpoint_y_mm.raw(), sp_x, sp_y);
  *yaw = wrap_pi(st.estimate_yaw_mrad.raw() / 1000.0);
  return true;
}

FollowerPlant::FollowerPlant(const Scenario& s, uint64_t seed, const Eigen::Vector3d& start,
                             double yaw0)
    : proxy_(proxy::ProxyConfig{}, 0),
      emu_([&] {
        EmulatorConfig e;
        e.seed = seed;
        e.model = model_config(s);
        return e;
      }()),
      nav_delay_(static_cast<uint64_t>(std::llround(s.navdata_delay_ms * 1000))),
      at_delay_(static_cast<uint64_t>(std::llround(s.at_delay_ms * 1000))),
      origin_m_(start),
      yaw0_rad_(yaw0) {}

void FollowerPlant::advance(uint64_t now_us, double wx, double wy) {
  const double t = static_cast<double>(now_us) / 1e6;
  // The wind in the model's own frame (rotated by the start yaw).
  const double c = std::cos(yaw0_rad_), s = std::sin(yaw0_rad_);
  emu_.model().set_wind(c * wx + s * wy, -s * wx + c * wy);
  std::vector<std::vector<uint8_t>> packets;
  emu_.advance(t, &packets);
  for (auto& p : packets)
    nav_delay_.push(now_us, std::move(p));
  std::vector<uint8_t> p;
  while (nav_delay_.pop(now_us, &p))
    proxy_.on_navdata_datagram(now_us, p.data(), p.size());
  proxy_.tick(now_us);
  if (proxy_.take_wake_request()) {
    const uint8_t wake[4] = {1, 0, 0, 0};
    emu_.on_navdata_request(t, wake, 4);
  }
  std::string d;
  while (proxy_.take_at_datagram(&d))
    at_delay_.push(now_us, d);
  while (at_delay_.pop(now_us, &d))
    emu_.on_at_datagram(t, d);
  size_t n = 0;
  while (const uint8_t* b = proxy_.serial_out().peek(&n)) {
    for (size_t i = 0; i < n; ++i) {
      if (!rx_.push(b[i])) continue;
      if (rx_.id() == static_cast<uint8_t>(msg::MsgId::NavState)) {
        msg::NavState nav;
        if (rx_.decode(nav)) navs.push_back(nav);
      } else if (rx_.id() == static_cast<uint8_t>(msg::MsgId::Heartbeat)) {
        msg::Heartbeat hb;
        if (rx_.decode(hb)) heartbeats.push_back(hb);
      }
    }
    proxy_.serial_out().consume(n, nullptr);
  }
}

void FollowerPlant::send(const msg::Command& c, uint64_t now_us) {
  uint8_t buf[frame::kMaxEncoded];
  const uint8_t n = tx_.encode(c, buf, sizeof buf);
  proxy_.on_serial_bytes(now_us, buf, n);
}

TrueState moved_to_world(TrueState t, const Eigen::Vector3d& origin_m, double yaw0_rad) {
  const double c = std::cos(yaw0_rad), s = std::sin(yaw0_rad);
  const double x = t.x_m, y = t.y_m, vx = t.vx_m_s, vy = t.vy_m_s;
  t.x_m = origin_m.x() + c * x - s * y;
  t.y_m = origin_m.y() + s * x + c * y;
  t.altitude_m += origin_m.z();
  t.vx_m_s = c * vx - s * vy;
  t.vy_m_s = s * vx + c * vy;
  t.yaw_rad = wrap_pi(t.yaw_rad + yaw0_rad);
  return t;
}

TrueState FollowerPlant::truth_world() const {
  return moved_to_world(emu_.model().truth(), origin_m_, yaw0_rad_);
}

}  // namespace tandem::sim::detail
