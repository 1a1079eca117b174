#include "tandem/ardrone/navdata_parser.hpp"

#include <bit>

namespace tandem::ardrone {

namespace {

// Bounded little-endian reader over one option's bytes.
class LeReader {
 public:
  LeReader(const uint8_t* p, size_t n) : p_(p), n_(n) {}
  uint8_t u8() { return pos_ < n_ ? p_[pos_++] : 0; }
  uint16_t u16() {
    const uint16_t lo = u8();
    return static_cast<uint16_t>(lo | (static_cast<uint16_t>(u8()) << 8));
  }
  uint32_t u32() {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= static_cast<uint32_t>(u8()) << (8 * i);
    return v;
  }
  int16_t i16() { return static_cast<int16_t>(u16()); }
  int32_t i32() { return static_cast<int32_t>(u32()); }
  float f32() { return std::bit_cast<float>(u32()); }

 private:
  const uint8_t* p_;
  size_t n_;
  size_t pos_ = 0;
};

void decode_demo(LeReader& r, DemoOption& d) {
  d.ctrl_state = r.u32();
  d.battery_percent = r.u32();
  d.theta_mdeg = r.f32();
  d.phi_mdeg = r.f32();
  d.psi_mdeg = r.f32();
  d.altitude_mm = r.i32();
  d.vx_mm_s = r.f32();
  d.vy_mm_s = r.f32();
  d.vz_mm_s = r.f32();
  d.num_frames = r.u32();
}

void decode_raw(LeReader& r, RawMeasures& m) {
  for (auto& a : m.raw_accs)
    a = r.u16();
  for (auto& g : m.raw_gyros)
    g = r.i16();
  for (auto& g : m.raw_gyros_110)
    g = r.i16();
  m.vbat_raw_mv = r.u32();
  m.us_debut_echo = r.u16();
  m.us_fin_echo = r.u16();
  m.us_association_echo = r.u16();
  m.us_distance_echo = r.u16();
  m.us_courbe_temps = r.u16();
  m.us_courbe_valeur = r.u16();
  m.us_courbe_ref = r.u16();
  m.flag_echo_ini = r.u16();
  m.nb_echo = r.u16();
  m.sum_echo = r.u32();
  m.alt_temp_raw = r.i32();
  m.gradient = r.i16();
}

void decode_phys(LeReader& r, PhysMeasures& m) {
  m.accs_temp = r.f32();
  m.gyro_temp = r.u16();
  for (auto& a : m.phys_accs)
    a = r.f32();
  for (auto& g : m.phys_gyros)
    g = r.f32();
  m.alim3v3 = r.u32();
  m.vref_epson = r.u32();
  m.vref_idg = r.u32();
}

void decode_altitude(LeReader& r, Altitude& a) {
  a.altitude_vision_mm = r.i32();
  a.altitude_vz_mm_s = r.f32();
  a.altitude_ref_mm = r.i32();
  a.altitude_raw_mm = r.i32();
  a.obs_acc_z = r.f32();
  a.obs_alt = r.f32();
  for (auto& x : a.obs_x)
    x = r.f32();
  a.obs_state = r.u32();
  for (auto& v : a.est_vb)
    v = r.f32();
  a.est_state = r.u32();
}

// Decodes a known option; false if it is shorter than its layout.
bool decode_option(uint16_t t, const uint8_t* p, uint16_t size, NavdataPacket* out) {
  LeReader r(p + 4, size - 4u);
  auto need = [&](uint16_t s) { return size >= s; };
  switch (t) {
    case tag::kDemo:
      if (!need(kDemoSize)) return false;
      decode_demo(r, out->demo);
      out->has_demo = true;
      return true;
    case tag::kTime:
      if (!need(kTimeSize)) return false;
      out->time.raw = r.u32();
      out->has_time = true;
      return true;
    case tag::kRawMeasures:
      if (!need(kRawMeasuresSize)) return false;
      decode_raw(r, out->raw_measures);
      out->has_raw_measures = true;
      return true;
    case tag::kPhysMeasures:
      if (!need(kPhysMeasuresSize)) return false;
      decode_phys(r, out->phys_measures);
      out->has_phys_measures = true;
      return true;
    case tag::kGyrosOffsets:
      if (!need(kGyrosOffsetsSize)) return false;
      for (auto& o : out->gyros_offsets.offset)
        o = r.f32();
      out->has_gyros_offsets = true;
      return true;
    case tag::kEulerAngles:
      if (!need(kEulerAnglesSize)) return false;
      out->euler_angles.theta_a_mdeg = r.f32();
      out->euler_angles.phi_a_mdeg = r.f32();
      out->has_euler_angles = true;
      return true;
    case tag::kTrims:
      if (!need(kTrimsSize)) return false;
      out->trims.angular_rates_trim_r = r.f32();
      out->trims.euler_angles_trim_theta = r.f32();
      out->trims.euler_angles_trim_phi = r.f32();
      out->has_trims = true;
      return true;
    case tag::kAltitude:
      if (!need(kAltitudeSize)) return false;
      decode_altitude(r, out->altitude);
      out->has_altitude = true;
      return true;
    case tag::kWatchdog:
      if (!need(kWatchdogSize)) return false;
      out->watchdog = r.i32();
      out->has_watchdog = true;
      return true;
    case tag::kWifi:
      if (!need(kWifiSize)) return false;
      out->wifi_link_quality = r.u32();
      out->has_wifi = true;
      return true;
    default:
      return true;  // not decoded: skipped by size
  }
}

uint32_t le32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
uint16_t le16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}

}  // namespace

const char* to_string(NavdataError e) {
  switch (e) {
    case NavdataError::None:
      return "ok";
    case NavdataError::TooShort:
      return "shorter than header and checksum (24 bytes)";
    case NavdataError::BadHeader:
      return "bad header magic";
    case NavdataError::OptionTruncated:
      return "truncated option header";
    case NavdataError::OptionTooSmall:
      return "option size below 4";
    case NavdataError::OptionPastEnd:
      return "option runs past the end";
    case NavdataError::OptionBadSize:
      return "option shorter than its layout";
    case NavdataError::TooManyOptions:
      return "too many options";
    case NavdataError::NoChecksum:
      return "no checksum option";
    case NavdataError::ChecksumBadSize:
      return "checksum option size is not 8";
    case NavdataError::TrailingBytes:
      return "bytes after the checksum option";
    case NavdataError::ChecksumMismatch:
      return "checksum mismatch";
  }
  return "?";
}

uint32_t navdata_checksum(const uint8_t* data, size_t len) {
  uint32_t sum = 0;
  for (size_t i = 0; i < len; ++i)
    sum += data[i];
  return sum;
}

NavdataError parse_navdata(const uint8_t* data, size_t len, NavdataPacket* out) {
  *out = NavdataPacket{};
  if (len < kHeaderSize + kChecksumSize) return NavdataError::TooShort;
  out->header = le32(data);
  out->state = le32(data + 4);
  out->sequence = le32(data + 8);
  out->vision_defined = le32(data + 12);
  if (out->header != kNavdataHeader && out->header != kNavdataHeader + 1)
    return NavdataError::BadHeader;
  size_t off = kHeaderSize;
  while (off < len) {
    if (len - off < 4) return NavdataError::OptionTruncated;
    const uint16_t t = le16(data + off);
    const uint16_t size = le16(data + off + 2);
    if (size < 4) return NavdataError::OptionTooSmall;
    if (size > len - off) return NavdataError::OptionPastEnd;
    if (out->option_count >= NavdataPacket::kMaxOptions) return NavdataError::TooManyOptions;
    out->options[out->option_count++] = OptionRef{t, size, static_cast<uint32_t>(off)};
    if (t == tag::kChecksum) {
      if (size != kChecksumSize) return NavdataError::ChecksumBadSize;
      out->has_checksum = true;
      out->checksum_stored = le32(data + off + 4);
      out->checksum_computed = navdata_checksum(data, off);
      if (off + size != len) return NavdataError::TrailingBytes;
      if (out->checksum_stored != out->checksum_computed) return NavdataError::ChecksumMismatch;
      return NavdataError::None;
    }
    if (!decode_option(t, data + off, size, out)) return NavdataError::OptionBadSize;
    off += size;
  }
  return NavdataError::NoChecksum;
}

}  // namespace tandem::ardrone
