#include <cmath>
#include <cstdio>
#include <sstream>

#include "tandem/ardrone/navdata_options.hpp"
#include "tandem/navdump/navdump.hpp"

namespace tandem::navdump {

using nlohmann::ordered_json;

namespace {
constexpr const char* kBitNames[32] = {"flying",
                                       "video_enabled",
                                       "vision_enabled",
                                       "control_algo",
                                       "altitude_control",
                                       "user_feedback_start",
                                       "command_ack",
                                       "camera_ready",
                                       "travelling",
                                       "usb_ready",
                                       "navdata_demo",
                                       "navdata_bootstrap",
                                       "motors_problem",
                                       "com_lost",
                                       "software_fault",
                                       "low_battery",
                                       "user_emergency_landing",
                                       "timer_elapsed",
                                       "magneto_needs_calib",
                                       "angles_out_of_range",
                                       "too_much_wind",
                                       "ultrasound_deaf",
                                       "cutout",
                                       "pic_version_ok",
                                       "atcodec_thread_on",
                                       "navdata_thread_on",
                                       "video_thread_on",
                                       "acquisition_thread_on",
                                       "ctrl_watchdog",
                                       "adc_watchdog",
                                       "com_watchdog",
                                       "emergency"};

constexpr const char* kMajor[] = {"default", "init",       "landed",   "flying",  "hovering",
                                  "test",    "taking_off", "goto_fix", "landing", "looping"};

std::string hex32(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", v);
  return b;
}

// JSON has no NaN/Inf: such floats (corrupted sensors) are written as null.
ordered_json num(float v) {
  return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}
template <size_t N>
ordered_json arr(const float (&a)[N]) {
  ordered_json j = ordered_json::array();
  for (float v : a)
    j.push_back(num(v));
  return j;
}
template <typename T, size_t N>
ordered_json arr(const T (&a)[N]) {
  ordered_json j = ordered_json::array();
  for (T v : a)
    j.push_back(v);
  return j;
}
}  // namespace

const char* state_bit_name(int bit) {
  return bit >= 0 && bit < 32 ? kBitNames[bit] : "?";
}

std::vector<std::string> state_bit_names(uint32_t state) {
  std::vector<std::string> out;
  for (int b = 0; b < 32; ++b)
    if (state >> b & 1u) out.emplace_back(kBitNames[b]);
  return out;
}

namespace {

// The options the packet carries, in order; the tags this parser does not know again apart.
void add_option_list(const ardrone::NavdataPacket& p, ordered_json* j) {
  ordered_json opts = ordered_json::array(), unknown = ordered_json::array();
  for (size_t i = 0; i < p.option_count; ++i) {
    const auto& o = p.options[i];
    const char* name = ardrone::option_name(o.tag);
    ordered_json e;
    e["tag"] = o.tag;
    e["name"] = name ? name : "unknown";
    e["size"] = o.size;
    opts.push_back(e);
    if (!name) unknown.push_back({{"tag", o.tag}, {"size", o.size}});
  }
  (*j)["options"] = opts;
  if (!unknown.empty()) (*j)["unknown_options"] = unknown;
}

ordered_json demo_json(const ardrone::DemoOption& m) {
  const uint32_t major = m.ctrl_state >> 16;
  return {{"ctrl_state", hex32(m.ctrl_state)},
          {"ctrl_major", major < 10 ? kMajor[major] : "unknown"},
          {"ctrl_minor", m.ctrl_state & 0xFFFFu},
          {"battery_percent", m.battery_percent},
          {"theta_mdeg", num(m.theta_mdeg)},
          {"phi_mdeg", num(m.phi_mdeg)},
          {"psi_mdeg", num(m.psi_mdeg)},
          {"altitude_mm", m.altitude_mm},
          {"vx_mm_s", num(m.vx_mm_s)},
          {"vy_mm_s", num(m.vy_mm_s)},
          {"vz_mm_s", num(m.vz_mm_s)},
          {"num_frames", m.num_frames}};
}

ordered_json raw_measures_json(const ardrone::RawMeasures& m) {
  return {{"raw_accs", arr(m.raw_accs)},
          {"raw_gyros", arr(m.raw_gyros)},
          {"raw_gyros_110", arr(m.raw_gyros_110)},
          {"vbat_raw_mv", m.vbat_raw_mv},
          {"us_debut_echo", m.us_debut_echo},
          {"us_fin_echo", m.us_fin_echo},
          {"us_association_echo", m.us_association_echo},
          {"us_distance_echo", m.us_distance_echo},
          {"us_courbe_temps", m.us_courbe_temps},
          {"us_courbe_valeur", m.us_courbe_valeur},
          {"us_courbe_ref", m.us_courbe_ref},
          {"flag_echo_ini", m.flag_echo_ini},
          {"nb_echo", m.nb_echo},
          {"sum_echo", m.sum_echo},
          {"alt_temp_raw", m.alt_temp_raw},
          {"gradient", m.gradient}};
}

ordered_json phys_measures_json(const ardrone::PhysMeasures& m) {
  return {{"accs_temp", num(m.accs_temp)},
          {"gyro_temp", m.gyro_temp},
          {"phys_accs_mg", arr(m.phys_accs)},
          {"phys_gyros_deg_s", arr(m.phys_gyros)},
          {"alim3v3", m.alim3v3},
          {"vref_epson", m.vref_epson},
          {"vref_idg", m.vref_idg}};
}

ordered_json altitude_json(const ardrone::Altitude& a) {
  return {{"altitude_vision_mm", a.altitude_vision_mm},
          {"altitude_vz_mm_s", num(a.altitude_vz_mm_s)},
          {"altitude_ref_mm", a.altitude_ref_mm},
          {"altitude_raw_mm", a.altitude_raw_mm},
          {"obs_acc_z", num(a.obs_acc_z)},
          {"obs_alt", num(a.obs_alt)},
          {"obs_x", arr(a.obs_x)},
          {"obs_state", a.obs_state},
          {"est_vb", arr(a.est_vb)},
          {"est_state", a.est_state}};
}

// Every decoded option the packet has, under its name, and the checksum's verdict.
void add_options(const ardrone::NavdataPacket& p, ordered_json* out) {
  ordered_json& j = *out;
  if (p.has_demo) j["demo"] = demo_json(p.demo);
  if (p.has_time) {
    j["time"] = {{"raw", hex32(p.time.raw)},
                 {"seconds", p.time.raw >> 21},
                 {"microseconds", p.time.raw & 0x1FFFFFu},
                 {"ms", static_cast<double>(p.time.to_us()) / 1000.0}};
  }
  if (p.has_raw_measures) j["raw_measures"] = raw_measures_json(p.raw_measures);
  if (p.has_phys_measures) j["phys_measures"] = phys_measures_json(p.phys_measures);
  if (p.has_gyros_offsets) j["gyros_offsets"] = arr(p.gyros_offsets.offset);
  if (p.has_euler_angles)
    j["euler_angles"] = {{"theta_a_mdeg", num(p.euler_angles.theta_a_mdeg)},
                         {"phi_a_mdeg", num(p.euler_angles.phi_a_mdeg)}};
  if (p.has_trims)
    j["trims"] = {{"angular_rates_trim_r", num(p.trims.angular_rates_trim_r)},
                  {"euler_angles_trim_theta", num(p.trims.euler_angles_trim_theta)},
                  {"euler_angles_trim_phi", num(p.trims.euler_angles_trim_phi)}};
  if (p.has_altitude) j["altitude"] = altitude_json(p.altitude);
  if (p.has_watchdog) j["watchdog"] = p.watchdog;
  if (p.has_wifi) j["wifi_link_quality"] = p.wifi_link_quality;
  if (p.has_checksum) {
    j["checksum"] = {{"stored", p.checksum_stored},
                     {"computed", p.checksum_computed},
                     {"valid", p.checksum_stored == p.checksum_computed}};
  } else {
    j["checksum"] = {{"valid", false}};
  }
}

}  // namespace

ordered_json to_json(const std::string& file, size_t index, const Datagram& d,
                     ardrone::NavdataError error, const ardrone::NavdataPacket& p) {
  ordered_json j;
  j["file"] = file;
  j["index"] = index;
  if (d.time_s >= 0) {
    j["frame"] = d.frame;
    j["capture_time_s"] = d.time_s;
  } else {
    j["offset"] = d.offset;
  }
  j["length"] = d.bytes.size();
  j["ok"] = error == ardrone::NavdataError::None;
  if (error != ardrone::NavdataError::None) j["error"] = ardrone::to_string(error);
  if (d.bytes.size() < ardrone::kHeaderSize) return j;
  j["header"] = hex32(p.header);
  j["state"] = hex32(p.state);
  j["state_bits"] = state_bit_names(p.state);
  j["sequence"] = p.sequence;
  j["vision_defined"] = p.vision_defined;
  add_option_list(p, &j);
  add_options(p, &j);
  return j;
}

std::string csv_header() {
  return "file,index,offset_or_frame,capture_time_s,length,ok,error,header,state,state_bits,"
         "sequence,vision_defined,ctrl_major,ctrl_minor,battery_percent,theta_mdeg,phi_mdeg,"
         "psi_mdeg,altitude_mm,vx_mm_s,vy_mm_s,vz_mm_s,time_ms,raw_acc_x,raw_acc_y,raw_acc_z,"
         "raw_gyro_x,raw_gyro_y,raw_gyro_z,vbat_raw_mv,phys_acc_x_mg,phys_acc_y_mg,phys_acc_z_mg,"
         "phys_gyro_x_deg_s,phys_gyro_y_deg_s,phys_gyro_z_deg_s,theta_a_mdeg,phi_a_mdeg,"
         "altitude_vision_mm,checksum_stored,checksum_computed,checksum_valid,option_count,"
         "options";
}

namespace {
std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}
std::string f(float v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream o;
  o.precision(9);
  o << v;
  return o.str();
}
}  // namespace

namespace {
// The columns of the decoded options, demo to checksum (empty where the packet lacks one).
// Writes into `o` as it is: the capture time's precision carries over, as it always has.
void csv_options(const ardrone::NavdataPacket& p, std::ostringstream& o) {
  if (p.has_demo) {
    const uint32_t major = p.demo.ctrl_state >> 16;
    o << (major < 10 ? kMajor[major] : "unknown") << ',' << (p.demo.ctrl_state & 0xFFFFu) << ','
      << p.demo.battery_percent << ',' << f(p.demo.theta_mdeg) << ',' << f(p.demo.phi_mdeg) << ','
      << f(p.demo.psi_mdeg) << ',' << p.demo.altitude_mm << ',' << f(p.demo.vx_mm_s) << ','
      << f(p.demo.vy_mm_s) << ',' << f(p.demo.vz_mm_s) << ',';
  } else {
    o << ",,,,,,,,,,";
  }
  if (p.has_time) o << static_cast<double>(p.time.to_us()) / 1000.0;
  o << ',';
  if (p.has_raw_measures) {
    const auto& m = p.raw_measures;
    for (auto v : m.raw_accs)
      o << v << ',';
    for (auto v : m.raw_gyros)
      o << v << ',';
    o << m.vbat_raw_mv << ',';
  } else {
    o << ",,,,,,,";
  }
  if (p.has_phys_measures) {
    for (float v : p.phys_measures.phys_accs)
      o << f(v) << ',';
    for (float v : p.phys_measures.phys_gyros)
      o << f(v) << ',';
  } else {
    o << ",,,,,,";
  }
  if (p.has_euler_angles) {
    o << f(p.euler_angles.theta_a_mdeg) << ',' << f(p.euler_angles.phi_a_mdeg) << ',';
  } else {
    o << ",,";
  }
  if (p.has_altitude) o << p.altitude.altitude_vision_mm;
  o << ',';
  if (p.has_checksum) {
    o << p.checksum_stored << ',' << p.checksum_computed << ','
      << (p.checksum_stored == p.checksum_computed ? 1 : 0) << ',';
  } else {
    o << ",,0,";
  }
}
}  // namespace

std::string to_csv(const std::string& file, size_t index, const Datagram& d,
                   ardrone::NavdataError error, const ardrone::NavdataPacket& p) {
  std::ostringstream o;
  const bool head = d.bytes.size() >= ardrone::kHeaderSize;
  o << csv_quote(file) << ',' << index << ',' << (d.time_s >= 0 ? d.frame : d.offset) << ',';
  if (d.time_s >= 0) {
    o.precision(6);
    o << std::fixed << d.time_s << std::defaultfloat;
  }
  o << ',' << d.bytes.size() << ',' << (error == ardrone::NavdataError::None ? 1 : 0) << ','
    << (error == ardrone::NavdataError::None ? "" : csv_quote(ardrone::to_string(error))) << ',';
  if (head) {
    std::string bits;
    for (const auto& b : state_bit_names(p.state))
      bits += (bits.empty() ? "" : "|") + b;
    o << hex32(p.header) << ',' << hex32(p.state) << ',' << bits << ',' << p.sequence << ','
      << p.vision_defined << ',';
  } else {
    o << ",,,,,";
  }
  csv_options(p, o);
  // The option list varies per packet: its count, and tag:size items joined by '|' as
  // state_bits are (the JSON output has them as objects).
  std::string opts;
  for (size_t i = 0; i < p.option_count; ++i)
    opts += (opts.empty() ? "" : "|") + std::to_string(p.options[i].tag) + ":" +
            std::to_string(p.options[i].size);
  o << (head ? std::to_string(p.option_count) : "") << ',' << opts;
  return o.str();
}

}  // namespace tandem::navdump
