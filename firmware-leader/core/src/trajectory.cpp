#include "tandem/leader/trajectory.hpp"

#include "tandem/leader/angles.hpp"
#include "tandem/leader/arith.hpp"

namespace tandem {
namespace leader {

namespace {

constexpr uint32_t kMaxDurationUs = 0x7FFFFFFFu;  // 35.8 min

// pi d in Q8 mm (pi * 256 = 804.247719), in 32 bits for d up to 65535 mm.
__attribute__((noinline)) uint32_t pi_q8(uint32_t d_mm) {
  return d_mm * 804u + (d_mm * 248u + 500u) / 1000u;
}

}  // namespace

// Waypoint segment i's deltas. Coordinates are limited to +-16 m (WaypointList), so
// deltas fit int16 and the squared length 32 bits.
void Trajectory::segment(uint8_t i, int16_t* d) const {
  const WaypointEntry& from = segment_start(i);
  const WaypointEntry& to = (*waypoints_)[i];
  d[0] = static_cast<int16_t>(to.x_mm - from.x_mm);
  d[1] = static_cast<int16_t>(to.y_mm - from.y_mm);
  d[2] = static_cast<int16_t>(to.alt_mm - from.alt_mm);
}

PlanResult Trajectory::plan(const Params& p, const WaypointList* waypoints) {
  shape_ = static_cast<msg::TrajectoryShape>(p[ParamId::Shape]);
  altitude_mm_ = p[ParamId::AltitudeMm];  // every range fits its member (params.hpp)
  speed_mm_s_ = static_cast<uint16_t>(p[ParamId::SpeedMmS]);
  accel_mm_s2_ = static_cast<uint16_t>(p[ParamId::AccelMmS2]);
  waypoints_ = nullptr;
  segment_valid_ = false;
  pass_hint_ = 0;
  duration_us_ = 0;
  uint32_t length_q8 = 0;
  uint8_t passes = 1;
  switch (shape_) {
    case msg::TrajectoryShape::Hover:
      duration_us_ = static_cast<uint32_t>(p[ParamId::HoverTimeS]) * 1000000u;
      return PlanResult::Ok;
    case msg::TrajectoryShape::Line:
      size_a_mm_ = static_cast<uint16_t>(p[ParamId::LineLengthMm]);
      reps_ = passes = static_cast<uint8_t>(2 * p[ParamId::LineCycles]);
      length_q8 = static_cast<uint32_t>(size_a_mm_) << 8;
      break;
    case msg::TrajectoryShape::Circle:
      size_a_mm_ = static_cast<uint16_t>(p[ParamId::CircleDiameterMm]);
      reps_ = static_cast<uint8_t>(p[ParamId::CircleRounds]);
      lap_q8_ = pi_q8(size_a_mm_);
      break;
    case msg::TrajectoryShape::FigureEight: {
      size_a_mm_ = static_cast<uint16_t>(p[ParamId::EightLengthMm]);
      size_b_mm_ = static_cast<uint16_t>(p[ParamId::EightWidthMm]);
      reps_ = static_cast<uint8_t>(p[ParamId::EightRounds]);
      // The phase advances along u = r phi with r = sqrt((W/2)^2 + H^2), the largest
      // |dp/dphi|, so the speed never exceeds the profile's (by 2e-4 at most: 2r is whole
      // mm, rounded down). One lap: 2 pi r = pi * 2r.
      const uint32_t w = size_a_mm_;
      const uint32_t h = size_b_mm_;
      lap_q8_ = pi_q8(isqrt32(w * w + 4u * h * h));
      break;
    }
    case msg::TrajectoryShape::Waypoints: {
      if (waypoints == nullptr || !waypoints->complete()) return PlanResult::NoWaypoints;
      waypoints_ = waypoints;
      start_ = WaypointEntry();
      start_.alt_mm = altitude_mm_;
      reps_ = waypoints->size();
      uint32_t duration = 0;
      for (uint8_t i = 0; i < reps_; ++i) {
        int16_t d[3];
        segment(i, d);
        uint32_t sq = 0;
        for (uint8_t k = 0; k < 3; ++k)
          sq += static_cast<uint32_t>(static_cast<int32_t>(d[k]) * d[k]);
        const WaypointEntry& w = (*waypoints)[i];
        // 32-bit shift: int is 16 bits on the AVR.
        const bool ok = segment_.plan(static_cast<uint32_t>(isqrt32(sq)) << 8,
                                      w.speed_mm_s != 0 ? w.speed_mm_s : speed_mm_s_, accel_mm_s2_);
        const uint32_t step = segment_.duration_us() + static_cast<uint32_t>(w.hold_ms) * 1000u;
        if (!ok || step > kMaxDurationUs - duration) {
          waypoints_ = nullptr;
          return PlanResult::TooLong;
        }
        duration += step;
        SegmentPlan& sp = segments_[i];
        sp.end_us = duration;
        sp.ramp_us = segment_.ramp_us();
        sp.cruise_us = segment_.cruise_us();
        sp.speed_mm_s = segment_.peak_speed_mm_s();
        // 2^40 / length: the covered fraction by one multiply (a segment under 1 mm
        // saturates it, within 2^-8 of its 1 mm).
        sp.gain = frac(256u, segment_.length_q8(), 32);
      }
      duration_us_ = duration;
      return PlanResult::Ok;
    }
  }
  if (passes == 1) {
    // The parameter ranges keep a whole figure under 2^31 Q8 mm (an eight's 2r is at
    // most sqrt(W^2 + 4 H^2) < 22361 mm).
    static_assert(805ll * 22361 * param_max::EightRounds < 0x7FFFFFFFll &&
                      805ll * param_max::CircleDiameterMm * param_max::CircleRounds < 0x7FFFFFFFll,
                  "figure lengths must fit 32 bits");
    length_q8 = lap_q8_ * reps_;
    // A lap is at least pi * 200 mm > 2^16 Q8 mm, so 2^48 / lap_q8 fits 32 bits.
    turn_gain_ = frac(65536u, lap_q8_, 32);
  }
  // Speed and acceleration are valid (parameter ranges): a refused profile is too long.
  if (!profile_.plan(length_q8, speed_mm_s_, accel_mm_s2_)) return PlanResult::TooLong;
  pass_us_ = profile_.duration_us();
  if (pass_us_ > kMaxDurationUs / passes) return PlanResult::TooLong;
  duration_us_ = pass_us_ * passes;
  return PlanResult::Ok;
}

Trajectory::Pose Trajectory::rest_pose(uint8_t repetition) const {
  Pose p;
  p.xy_q8[0] = p.xy_q8[1] = 0;
  p.alt_mm = altitude_mm_;
  p.yaw = Angle16();
  p.repetition = repetition;
  return p;
}

Trajectory::Pose Trajectory::pose(uint32_t t_us) const {
  switch (shape_) {
    case msg::TrajectoryShape::Line:
      return line(t_us);
    case msg::TrajectoryShape::Circle:
    case msg::TrajectoryShape::FigureEight:
      return round_figure(t_us);
    case msg::TrajectoryShape::Waypoints:
      return waypoint(t_us);
    default:
      return rest_pose(0);
  }
}

Setpoint Trajectory::at(uint32_t t_us) const {
  Pose p[3];  // t - h, t, t + h
  p[0] = pose(t_us > kDiffUs ? t_us - kDiffUs : 0u);
  p[1] = pose(t_us);
  p[2] = pose(t_us + kDiffUs);
  int16_t v[2], a[2];
  for (uint8_t k = 0; k < 2; ++k) {
    // Q8 mm over 2h = 1/4 s -> mm/s: / 64. Q8 mm over h^2 = 1/64 s^2 -> mm/s^2: / 4.
    v[k] = sat16(rshift(p[2].xy_q8[k] - p[0].xy_q8[k], 6));
    a[k] = sat16(rshift(p[2].xy_q8[k] - 2 * p[1].xy_q8[k] + p[0].xy_q8[k], 2));
  }
  Setpoint sp;
  sp.x = MillimetresQ8::from_raw(p[1].xy_q8[0]);
  sp.y = MillimetresQ8::from_raw(p[1].xy_q8[1]);
  sp.vx = MmPerS16::from_raw(v[0]);
  sp.vy = MmPerS16::from_raw(v[1]);
  sp.ax = MmPerS2_16::from_raw(a[0]);
  sp.ay = MmPerS2_16::from_raw(a[1]);
  sp.alt = Millimetres16::from_raw(p[1].alt_mm);
  sp.yaw = p[1].yaw;
  // Binary-angle steps over 1/4 s -> mrad/s: 4 * 0.0958738 = 12566 / 2^15.
  sp.yaw_rate = MradPerS16::from_raw(sat16(mulq(shortest_turn(p[0].yaw, p[2].yaw), 12566, 15)));
  sp.repetition = p[1].repetition;
  sp.done = t_us >= duration_us_;
  return sp;
}

Trajectory::Pose Trajectory::line(uint32_t t_us) const {
  if (t_us >= duration_us_) return rest_pose(static_cast<uint8_t>(reps_ - 1));  // back at 0
  Pose p = rest_pose(0);
  // The pass: from the last one found (a hint: the result depends on t_us only), two
  // multiplications instead of a division in the usual case.
  uint8_t k = pass_hint_;
  while (k > 0 && static_cast<uint32_t>(k) * pass_us_ > t_us)
    --k;
  while (static_cast<uint32_t>(k + 1) * pass_us_ <= t_us)
    ++k;
  pass_hint_ = k;
  const uint32_t s = profile_.at(t_us - k * pass_us_);
  p.xy_q8[1] = static_cast<int32_t>((k & 1u) == 0 ? s : profile_.length_q8() - s);
  p.repetition = static_cast<uint8_t>(k);
  return p;
}

Trajectory::Pose Trajectory::round_figure(uint32_t t_us) const {
  Pose p = rest_pose(0);
  // Path angle as a binary angle, 65536 per lap: s / lap in Q16 by one multiply.
  const uint32_t turns = umul_hi(profile_.at(t_us), turn_gain_);
  const uint32_t lap = turns >> 16;
  p.repetition = static_cast<uint8_t>(lap >= reps_ ? reps_ - 1u : lap);
  const Angle16 th = Angle16::from_raw(static_cast<uint16_t>(turns & 0xFFFFu));
  // Sizes are <= 10000 mm: int16 operands. (D/2)(cos - 1), (D/2) sin: D * Q14 >> 7 = Q8 mm.
  const int16_t a = static_cast<int16_t>(size_a_mm_);
  const int16_t sn = sin_q14(th);
  if (shape_ == msg::TrajectoryShape::Circle) {
    p.xy_q8[0] = mul_q7(a, cos_q14(th)) - mul_q7(a, 16384);
    p.xy_q8[1] = mul_q7(a, sn);
    p.yaw = th;  // radial, outward: the x axis is perpendicular to the circumference
  } else {
    p.xy_q8[1] = mul_q7(a, sn);                                               // (W/2) sin phi
    p.xy_q8[0] = mul_q7(static_cast<int16_t>(size_b_mm_), sin_q14(th + th));  // (H/2) sin 2 phi
  }
  return p;
}

const WaypointEntry& Trajectory::segment_start(uint8_t i) const {
  return i > 0 ? (*waypoints_)[static_cast<uint8_t>(i - 1)] : start_;
}

void Trajectory::load_segment(uint8_t i) const {
  if (segment_valid_ && segment_index_ == i) return;
  segment(i, seg_d_mm_);
  const SegmentPlan& sp = segments_[i];
  segment_.restore(sp.speed_mm_s, sp.ramp_us, sp.cruise_us);
  segment_index_ = i;
  segment_valid_ = true;
}

namespace {
// d * f in Q8 mm (rounded; GCC shifts signed values arithmetically) for a segment
// delta d (mm, |d| <= 32000) and a fraction f in Q16, [0, 2^16]: a 16 x 16-bit multiply.
__attribute__((noinline)) int32_t scale_q8(int16_t d, uint32_t f) {
  if (f > 0xFFFFu) return static_cast<int32_t>(d) * 256;
  return (static_cast<int32_t>(d) * static_cast<int32_t>(static_cast<uint16_t>(f)) + 128) >> 8;
}
}  // namespace

Trajectory::Pose Trajectory::waypoint(uint32_t t_us) const {
  const WaypointList& list = *waypoints_;
  uint8_t i = 0;
  uint32_t start = 0;
  const SegmentPlan* sp = segments_;
  while (i + 1 < list.size() && t_us >= sp->end_us) {
    start = sp->end_us;
    ++sp;
    ++i;
  }
  load_segment(i);
  const WaypointEntry& from = segment_start(i);
  // Fraction of the segment covered, Q16 (exactly 1 at the end and while holding):
  // s * 2^8 < 2^32 (a segment is under 2^24 Q8 mm) times 2^40 / length, over 2^32.
  const uint32_t s = segment_.at(t_us > start ? t_us - start : 0u);
  const uint32_t f = s >= segment_.length_q8() ? 65536u : umul_hi(s << 8, sp->gain);
  Pose p;
  p.repetition = i;
  p.xy_q8[0] = static_cast<int32_t>(from.x_mm) * 256 + scale_q8(seg_d_mm_[0], f);
  p.xy_q8[1] = static_cast<int32_t>(from.y_mm) * 256 + scale_q8(seg_d_mm_[1], f);
  p.alt_mm = static_cast<int16_t>(from.alt_mm + ((scale_q8(seg_d_mm_[2], f) + 128) >> 8));
  p.yaw = list[i].yaw;  // the yaw loop turns to it at its rate limit
  return p;
}

}  // namespace leader
}  // namespace tandem
