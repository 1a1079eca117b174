#include "tandem/ardrone/navdata_writer.hpp"

#include <bit>

#include "tandem/ardrone/navdata_parser.hpp"

namespace tandem::ardrone {

NavdataWriter::NavdataWriter(uint32_t state, uint32_t sequence, uint32_t vision_defined) {
  buf_.reserve(512);
  u32(kNavdataHeader);
  u32(state);
  u32(sequence);
  u32(vision_defined);
}

void NavdataWriter::u16(uint16_t v) {
  buf_.push_back(static_cast<uint8_t>(v & 0xFF));
  buf_.push_back(static_cast<uint8_t>(v >> 8));
}
void NavdataWriter::u32(uint32_t v) {
  for (int i = 0; i < 4; ++i)
    buf_.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void NavdataWriter::f32(float v) {
  u32(std::bit_cast<uint32_t>(v));
}
void NavdataWriter::begin(uint16_t tag, uint16_t size) {
  u16(tag);
  u16(size);
}

void NavdataWriter::demo(const DemoOption& d) {
  begin(tag::kDemo, kDemoSize);
  u32(d.ctrl_state);
  u32(d.battery_percent);
  f32(d.theta_mdeg);
  f32(d.phi_mdeg);
  f32(d.psi_mdeg);
  i32(d.altitude_mm);
  f32(d.vx_mm_s);
  f32(d.vy_mm_s);
  f32(d.vz_mm_s);
  u32(d.num_frames);
  // Deprecated detection/camera fields (offsets 44..148): zero, as the drone sends them
  // when no tag is detected.
  zeros(kDemoSize - 44);
}

void NavdataWriter::time(TimeOption t) {
  begin(tag::kTime, kTimeSize);
  u32(t.raw);
}

void NavdataWriter::raw_measures(const RawMeasures& m) {
  begin(tag::kRawMeasures, kRawMeasuresSize);
  for (uint16_t a : m.raw_accs)
    u16(a);
  for (int16_t g : m.raw_gyros)
    u16(static_cast<uint16_t>(g));
  for (int16_t g : m.raw_gyros_110)
    u16(static_cast<uint16_t>(g));
  u32(m.vbat_raw_mv);
  for (uint16_t v :
       {m.us_debut_echo, m.us_fin_echo, m.us_association_echo, m.us_distance_echo,
        m.us_courbe_temps, m.us_courbe_valeur, m.us_courbe_ref, m.flag_echo_ini, m.nb_echo})
    u16(v);
  u32(m.sum_echo);
  i32(m.alt_temp_raw);
  u16(static_cast<uint16_t>(m.gradient));
}

void NavdataWriter::phys_measures(const PhysMeasures& m) {
  begin(tag::kPhysMeasures, kPhysMeasuresSize);
  f32(m.accs_temp);
  u16(m.gyro_temp);
  for (float a : m.phys_accs)
    f32(a);
  for (float g : m.phys_gyros)
    f32(g);
  u32(m.alim3v3);
  u32(m.vref_epson);
  u32(m.vref_idg);
}

void NavdataWriter::euler_angles(const EulerAngles& e) {
  begin(tag::kEulerAngles, kEulerAnglesSize);
  f32(e.theta_a_mdeg);
  f32(e.phi_a_mdeg);
}

void NavdataWriter::altitude(const Altitude& a) {
  begin(tag::kAltitude, kAltitudeSize);
  i32(a.altitude_vision_mm);
  f32(a.altitude_vz_mm_s);
  i32(a.altitude_ref_mm);
  i32(a.altitude_raw_mm);
  f32(a.obs_acc_z);
  f32(a.obs_alt);
  for (float x : a.obs_x)
    f32(x);
  u32(a.obs_state);
  for (float v : a.est_vb)
    f32(v);
  u32(a.est_state);
}

void NavdataWriter::watchdog(int32_t v) {
  begin(tag::kWatchdog, kWatchdogSize);
  i32(v);
}

void NavdataWriter::wifi(uint32_t link_quality) {
  begin(tag::kWifi, kWifiSize);
  u32(link_quality);
}

void NavdataWriter::vision_detect_none() {
  begin(tag::kVisionDetect, kVisionDetectSize);
  zeros(kVisionDetectSize - 4);
}

void NavdataWriter::raw_option(uint16_t t, const uint8_t* payload, size_t len) {
  begin(t, static_cast<uint16_t>(len + 4));
  buf_.insert(buf_.end(), payload, payload + len);
}

std::vector<uint8_t> NavdataWriter::finish() {
  const uint32_t cks = navdata_checksum(buf_.data(), buf_.size());
  begin(tag::kChecksum, kChecksumSize);
  u32(cks);
  return std::move(buf_);
}

}  // namespace tandem::ardrone
