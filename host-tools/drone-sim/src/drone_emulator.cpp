#include "tandem/sim/drone_emulator.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>

#include "tandem/ardrone/navdata_options.hpp"
#include "tandem/ardrone/navdata_writer.hpp"

namespace tandem::sim {

namespace st = ardrone::state;
namespace tg = ardrone::tag;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDegPerRad = 180.0 / kPi;

// Keys of the SDK's common category: no CONFIG_IDS needed on the 2.0.
bool common_key(const std::string& k) {
  for (const char* p : {"general:", "network:", "pic:", "gps:"})
    if (k.rfind(p, 0) == 0) return true;
  return false;
}

bool parse_double(const std::string& s, double* out) {
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(d)) return false;
  *out = d;
  return true;
}

// A decimal integer in [0, max], nothing else (no sign, exponent or fraction).
bool parse_uint(const std::string& s, uint64_t max, uint64_t* out) {
  if (s.empty() || s.size() > 20) return false;
  uint64_t v = 0;
  for (char ch : s) {
    if (ch < '0' || ch > '9') return false;
    const uint64_t digit = static_cast<uint64_t>(ch - '0');
    if (v > (max - digit) / 10) return false;
    v = v * 10 + digit;
  }
  *out = v;
  return true;
}

// Options the emulator models, in tag order.
constexpr uint16_t kModelled[] = {tg::kDemo,         tg::kTime,        tg::kRawMeasures,
                                  tg::kPhysMeasures, tg::kEulerAngles, tg::kAltitude,
                                  tg::kVisionDetect};
}  // namespace

DroneEmulator::DroneEmulator(const EmulatorConfig& config)
    : config_(config),
      model_(config.model, config.seed),
      navdata_options_(ardrone::option_bit(tg::kDemo) | ardrone::option_bit(tg::kVisionDetect)) {
  config_values_["general:navdata_demo"] = "FALSE";
  config_values_["general:navdata_options"] = std::to_string(navdata_options_);
  config_values_["control:euler_angle_max"] = std::to_string(config.model.euler_angle_max_rad);
  config_values_["control:control_vz_max"] = std::to_string(config.model.vz_max_m_s * 1000);
  config_values_["control:control_yaw"] = std::to_string(config.model.yaw_rate_max_rad_s);
  config_values_["control:altitude_max"] = std::to_string(config.model.altitude_max_m * 1000);
  config_values_["general:com_watchdog"] = "2";
}

double DroneEmulator::period_s() const {
  if (navdata_demo_ < 0) return config_.bootstrap_period_s;
  return navdata_demo_ == 1 ? config_.demo_period_s : config_.full_period_s;
}

double DroneEmulator::next_navdata_s() const {
  return streaming_ ? next_packet_s_ : std::numeric_limits<double>::infinity();
}

const std::string* DroneEmulator::config_value(const std::string& key) const {
  const auto it = config_values_.find(key);
  return it == config_values_.end() ? nullptr : &it->second;
}

void DroneEmulator::update_watchdogs(double t_s) {
  const double silent = t_s - last_command_s_;
  com_watchdog_ = silent >= config_.com_watchdog_s;
  if (had_traffic_ && !com_lost_ && silent >= config_.com_lost_s) {
    com_lost_ = true;
    stop_streaming_ = true;
    ++stats_.com_lost_events;
    model_.command_link_lost();
  }
}

void DroneEmulator::advance(double t_s, std::vector<std::vector<uint8_t>>* out) {
  if (!(t_s > time_s_)) return;
  while (streaming_ && next_packet_s_ <= t_s) {
    model_.step(next_packet_s_ - time_s_);
    time_s_ = next_packet_s_;
    update_watchdogs(time_s_);
    std::vector<uint8_t> p = make_packet();
    if (out) out->push_back(std::move(p));
    ++stats_.navdata_sent;
    next_packet_s_ += period_s();
    // Com lost: Parrot's program stops talking to the client after telling it once.
    if (stop_streaming_) {
      streaming_ = false;
      stop_streaming_ = false;
    }
  }
  model_.step(t_s - time_s_);
  time_s_ = t_s;
  update_watchdogs(time_s_);
}

void DroneEmulator::on_navdata_request(double t_s, const uint8_t*, size_t) {
  ++stats_.wakeups;
  if (!streaming_) next_packet_s_ = std::max(t_s, time_s_);
  streaming_ = true;
}

void DroneEmulator::on_at_datagram(double t_s, std::string_view datagram) {
  ++stats_.at_datagrams;
  size_t errors = 0;
  const auto commands = ardrone::parse_at_datagram(datagram, &errors);
  stats_.malformed += static_cast<uint32_t>(errors);
  for (const auto& c : commands) {
    if (c.seq == 1) {
      last_seq_ = 1;  // resets the counter
    } else if (c.seq <= last_seq_) {
      ++stats_.seq_rejected;
      continue;
    } else {
      last_seq_ = c.seq;
    }
    ++stats_.commands;
    apply(t_s, c);
  }
}

void DroneEmulator::apply(double t_s, const ardrone::AtCommand& c) {
  const bool ids = ids_pending_;
  ids_pending_ = false;
  last_command_s_ = t_s;
  had_traffic_ = true;
  com_watchdog_ = false;
  com_lost_ = false;
  if (c.name == "REF") {
    const uint32_t bits = static_cast<uint32_t>(c.int_arg(0));
    model_.set_ref((bits & ardrone::kRefTakeoff) != 0, (bits & ardrone::kRefEmergency) != 0);
  } else if (c.name == "PCMD" || c.name == "PCMD_MAG") {
    const int flag = c.int_arg(0);
    model_.set_pcmd((flag & ardrone::kPcmdProgressive) != 0, ardrone::at_float_value(c.int_arg(1)),
                    ardrone::at_float_value(c.int_arg(2)), ardrone::at_float_value(c.int_arg(3)),
                    ardrone::at_float_value(c.int_arg(4)));
  } else if (c.name == "FTRIM") {
    if (model_.flat_trim()) ++stats_.flat_trims;
  } else if (c.name == "CONFIG_IDS") {
    ids_pending_ = true;
  } else if (c.name == "CONFIG") {
    apply_config(c.str_arg(0), c.str_arg(1), ids);
  } else if (c.name == "CTRL") {
    const int mode = c.int_arg(0);
    if (mode == ardrone::kCtrlAckControl || mode == ardrone::kCtrlNoControl) command_ack_ = false;
  } else if (c.name == "COMWDG") {
    // Watchdog reset: done above for every accepted command.
  } else {
    ++stats_.unknown;
  }
}

void DroneEmulator::apply_config(const std::string& key, const std::string& value, bool ids) {
  command_ack_ = true;  // the drone acknowledges every CONFIG it received
  if (config_.drone_version >= 2 && !common_key(key) && !ids) {
    ++stats_.config_ignored;
    return;
  }
  config_values_[key] = value;
  double d = 0;
  if (key == "general:navdata_demo") {
    navdata_demo_ = (value == "TRUE" || value == "true" || value == "1") ? 1 : 0;
  } else if (key == "general:navdata_options") {
    uint64_t mask = 0;
    if (parse_uint(value, UINT32_MAX, &mask)) {
      navdata_options_ = static_cast<uint32_t>(mask);
    } else {
      ++stats_.config_invalid;  // kept: the previous options stay in force
    }
  } else if (key == "control:euler_angle_max" || key == "control:control_vz_max" ||
             key == "control:control_yaw" || key == "control:altitude_max") {
    if (!parse_double(value, &d) || d <= 0) {
      ++stats_.config_invalid;
      return;
    }
    const DroneModelConfig& m = model_.config();
    double e = m.euler_angle_max_rad, vz = m.vz_max_m_s, yaw = m.yaw_rate_max_rad_s,
           alt = m.altitude_max_m;
    if (key == "control:euler_angle_max") e = d;         // rad
    if (key == "control:control_vz_max") vz = d / 1000;  // mm/s
    if (key == "control:control_yaw") yaw = d;           // rad/s
    if (key == "control:altitude_max") alt = d / 1000;   // mm
    model_.set_limits(e, vz, yaw, alt);
  }
}

std::vector<uint8_t> DroneEmulator::make_packet() {
  const DroneTelemetry t = model_.telemetry();
  uint32_t s = t.state_bits;
  if (navdata_demo_ < 0) s |= st::kNavdataBootstrap;
  if (navdata_demo_ == 1) s |= st::kNavdataDemo;
  if (command_ack_) s |= st::kCommandAck;
  if (com_watchdog_) s |= st::kComWatchdog;
  if (com_lost_) s |= st::kComLost;
  last_state_ = s;
  ardrone::NavdataWriter w(s, ++sequence_, navdata_demo_ < 0 ? 0 : 1);
  if (navdata_demo_ < 0) return w.finish();

  const TrueState& truth = model_.truth();
  for (uint16_t tag : kModelled) {
    if (demo_mode() && (navdata_options_ & ardrone::option_bit(tag)) == 0) continue;
    switch (tag) {
      case tg::kDemo:
        w.demo(t.demo);
        break;
      case tg::kTime:
        w.time(ardrone::TimeOption::from_us(t.drone_time_us));
        break;
      case tg::kRawMeasures: {
        // Linear ADC maps: accelerometers 2048 + 0.512 counts/mg, gyros 16 counts per
        // deg/s; battery 10.5 V empty to 12.6 V full (docs/emulator.md).
        ardrone::RawMeasures m;
        const double th = t.demo.theta_mdeg / 1000 / kDegPerRad,
                     ph = t.demo.phi_mdeg / 1000 / kDegPerRad;
        const double ax = 1000 * std::sin(th), ay = -1000 * std::cos(th) * std::sin(ph),
                     az = -1000 * std::cos(th) * std::cos(ph);
        m.raw_accs[0] = static_cast<uint16_t>(std::lround(2048 + 0.512 * ax));
        m.raw_accs[1] = static_cast<uint16_t>(std::lround(2048 + 0.512 * ay));
        m.raw_accs[2] = static_cast<uint16_t>(std::lround(2048 - 0.512 * az));
        m.raw_gyros[2] = static_cast<int16_t>(std::lround(truth.yaw_rate_rad_s * kDegPerRad * 16));
        m.vbat_raw_mv = static_cast<uint32_t>(std::lround(10500 + 21 * model_.battery_pct()));
        m.us_distance_echo = static_cast<uint16_t>(std::min<int32_t>(t.demo.altitude_mm, 6000));
        w.raw_measures(m);
        break;
      }
      case tg::kPhysMeasures: {
        ardrone::PhysMeasures m;
        const double th = t.demo.theta_mdeg / 1000 / kDegPerRad,
                     ph = t.demo.phi_mdeg / 1000 / kDegPerRad;
        m.accs_temp = 45;
        m.gyro_temp = 55738;
        m.phys_accs[0] = static_cast<float>(1000 * std::sin(th));
        m.phys_accs[1] = static_cast<float>(-1000 * std::cos(th) * std::sin(ph));
        m.phys_accs[2] = static_cast<float>(-1000 * std::cos(th) * std::cos(ph));
        m.phys_gyros[2] = static_cast<float>(truth.yaw_rate_rad_s * kDegPerRad);
        w.phys_measures(m);
        break;
      }
      case tg::kEulerAngles:
        w.euler_angles({t.demo.theta_mdeg, t.demo.phi_mdeg});
        break;
      case tg::kAltitude: {
        ardrone::Altitude a;
        a.altitude_vision_mm = t.demo.altitude_mm;
        a.altitude_raw_mm = t.demo.altitude_mm;
        a.altitude_vz_mm_s = -t.demo.vz_mm_s;
        a.altitude_ref_mm =
            static_cast<int32_t>(std::lround(model_.config().takeoff_height_m * 1000));
        w.altitude(a);
        break;
      }
      case tg::kVisionDetect:
        w.vision_detect_none();
        break;
      default:
        break;
    }
  }
  return w.finish();
}

}  // namespace tandem::sim
