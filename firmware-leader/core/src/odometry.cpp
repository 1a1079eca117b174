#include "tandem/leader/odometry.hpp"

#include "tandem/leader/angles.hpp"
#include "tandem/leader/arith.hpp"

namespace tandem {
namespace leader {

void Odometry::reset() {
  for (uint8_t k = 0; k < 2; ++k)
    pos_q8_[k] = pos_rem_[k] = 0;
  yaw_unwrapped_ = 0;
  // Without a sample yet, the next one defines the heading.
  yaw0_set_ = have_sample_;
  yaw0_ = last_yaw_;
  rotate();  // the last velocity, seen from the new world frame
}

void Odometry::rotate() {
  const Angle16 yaw = last_yaw_ - yaw0_;
  // int16 x int16 products (cheap on the AVR); body velocities are bounded by 16 m/s
  // (the AR.Drone flies at most 5 m/s) so the Q14 sums stay below 2^29.
  const int16_t c = cos_q14(yaw);  // Q14
  const int16_t s = sin_q14(yaw);
  const int16_t f = static_cast<int16_t>(clamp_abs(v_body_[0], 16000));
  const int16_t r = static_cast<int16_t>(clamp_abs(v_body_[1], 16000));
  v_world_[0] = q14(static_cast<int32_t>(f) * c - static_cast<int32_t>(r) * s);
  v_world_[1] = q14(static_cast<int32_t>(f) * s + static_cast<int32_t>(r) * c);
}

uint32_t Odometry::update(const msg::NavState& n) {
  const Angle16 yaw = angle_from_mrad(n.yaw_mrad.raw());
  dt_q16_ = 0;
  const uint32_t t = n.drone_time_us.raw();
  uint32_t dt = t - last_time_us_;  // modular: the drone clock wraps at 2^32 us
  if (have_sample_) {
    if (dt == 0 && n.navdata_seq == last_seq_) return 0;  // the same packet again
    yaw_unwrapped_ += shortest_turn(last_yaw_, yaw);
  } else {
    dt = 0;
  }
  if (!yaw0_set_) {
    yaw0_ = yaw;
    yaw_unwrapped_ = 0;
    yaw0_set_ = true;
  }
  have_sample_ = true;
  last_time_us_ = t;
  last_seq_ = n.navdata_seq;
  last_yaw_ = yaw;
  altitude_mm_ = n.altitude_mm.raw();
  v_body_[0] = n.vx_mm_s.raw();
  v_body_[1] = n.vy_mm_s.raw();
  const int16_t before[2] = {v_world_[0], v_world_[1]};
  rotate();
  if (dt > kMaxGapUs) return 0;  // a gap (or the clock went back): re-base, do not move
  // dt in Q16 seconds: dt_us * 65536 / 1e6 = dt_us * 1024 / 15625, remainder carried
  // so no time is lost over many samples.
  // The division by 15625 as a multiply by 2^32 / 15625 (rounded up), corrected to the
  // exact floor: a division costs twice as much on the AVR.
  const uint32_t num = dt * 1024u + dt_rem_;
  uint32_t whole = umul_hi(num, 274878u);
  if (whole * 15625u > num) --whole;
  const int32_t dt_q16 = static_cast<int32_t>(whole);
  dt_rem_ = static_cast<uint16_t>(num - whole * 15625u);
  dt_q16_ = static_cast<uint16_t>(whole);
  for (uint8_t k = 0; k < 2; ++k) {
    // (v1 + v2)/2 [mm/s] * dt [Q16 s] = Q16 mm / 2 -> Q8 mm is / 2^9; |v1 + v2| <= 65534
    // and dt_q16 <= 32768 (kMaxGapUs) keep the product within 31 bits. The low 9 bits
    // are carried to the next sample.
    const int32_t total = (static_cast<int32_t>(before[k]) + v_world_[k]) * dt_q16 + pos_rem_[k];
    const int32_t q = total >> 9;  // floor: GCC shifts signed values arithmetically
    pos_q8_[k] += q;
    pos_rem_[k] = static_cast<uint16_t>(total - q * 512);
  }
  return dt;
}

}  // namespace leader
}  // namespace tandem
