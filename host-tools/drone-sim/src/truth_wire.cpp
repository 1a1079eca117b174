#include "tandem/sim/truth_wire.hpp"

#include <cstring>

namespace tandem::sim {

namespace {

constexpr uint8_t kMagic[4] = {'T', 'R', 'U', '1'};

void put_u32(uint32_t v, uint8_t** p) {
  for (int i = 0; i < 4; ++i)
    *(*p)++ = uint8_t(v >> (8 * i));
}

uint32_t get_u32(const uint8_t** p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= uint32_t(*(*p)++) << (8 * i);
  return v;
}

void put_f64(double d, uint8_t** p) {
  uint64_t v;
  std::memcpy(&v, &d, 8);
  for (int i = 0; i < 8; ++i)
    *(*p)++ = uint8_t(v >> (8 * i));
}

double get_f64(const uint8_t** p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= uint64_t(*(*p)++) << (8 * i);
  double d;
  std::memcpy(&d, &v, 8);
  return d;
}

}  // namespace

void encode_truth(const TruthSample& s, uint8_t* out) {
  std::memcpy(out, kMagic, 4);
  uint8_t* p = out + 4;
  put_u32(s.sequence, &p);
  const TrueState& t = s.state;
  for (double d : {s.t_s, t.x_m, t.y_m, t.altitude_m, t.vx_m_s, t.vy_m_s, t.vz_up_m_s, t.roll_rad,
                   t.pitch_rad, t.yaw_rad, t.yaw_rate_rad_s})
    put_f64(d, &p);
  *p = uint8_t(t.phase);
}

bool decode_truth(const uint8_t* data, size_t size, TruthSample* out) {
  if (size != kTruthDatagramBytes || std::memcmp(data, kMagic, 4) != 0) return false;
  if (data[kTruthDatagramBytes - 1] > uint8_t(FlightPhase::Emergency)) return false;
  const uint8_t* p = data + 4;
  out->sequence = get_u32(&p);
  TrueState& t = out->state;
  for (double* d : {&out->t_s, &t.x_m, &t.y_m, &t.altitude_m, &t.vx_m_s, &t.vy_m_s, &t.vz_up_m_s,
                    &t.roll_rad, &t.pitch_rad, &t.yaw_rad, &t.yaw_rate_rad_s})
    *d = get_f64(&p);
  t.phase = FlightPhase(*p);
  return true;
}

}  // namespace tandem::sim
