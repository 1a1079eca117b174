#include "tandem/leader/trajectory.hpp"

#include "tandem/leader/angles.hpp"
#include "tandem/leader/arith.hpp"

namespace tandem {
namespace leader {

namespace {

constexpr uint32_t kMaxDurationUs = 0x7FFFFFFFu;  // 35.8 min

// The point a waypoint segment starts from: the previous waypoint, or the start point.
WaypointEntry segment_start(const WaypointList& list, uint8_t i, int16_t altitude_mm) {
  if (i > 0) return list[static_cast<uint8_t>(i - 1)];
  WaypointEntry start;
  start.alt_mm = altitude_mm;
  return start;
}

// pi d in Q8 mm (pi * 256 = 804.247719), in 32 bits for d up to 65535 mm.
__attribute__((noinline)) uint32_t pi_q8(uint32_t d_mm) {
  return d_mm * 804u + (d_mm * 248u + 500u) / 1000u;
}

}  // namespace

// Waypoint segment i. Coordinates are limited to +-16 m (WaypointList), so deltas fit
// int16 and the squared length 32 bits.
bool Trajectory::segment(uint8_t i, MotionProfile* m, int16_t* d) const {
  const WaypointEntry from = segment_start(*waypoints_, i, altitude_mm_);
  const WaypointEntry& to = (*waypoints_)[i];
  d[0] = static_cast<int16_t>(to.x_mm - from.x_mm);
  d[1] = static_cast<int16_t>(to.y_mm - from.y_mm);
  d[2] = static_cast<int16_t>(to.alt_mm - from.alt_mm);
  uint32_t sq = 0;
  for (uint8_t k = 0; k < 3; ++k)
    sq += static_cast<uint32_t>(static_cast<int32_t>(d[k]) * d[k]);
  return m->plan(static_cast<uint32_t>(isqrt32(sq))
                     << 8,  // 32-bit shift: int is 16 bits on the AVR
                 to.speed_mm_s != 0 ? to.speed_mm_s : speed_mm_s_, accel_mm_s2_);
}

PlanResult Trajectory::plan(const Params& p, const WaypointList* waypoints) {
  shape_ = static_cast<msg::TrajectoryShape>(p[ParamId::Shape]);
  altitude_mm_ = p[ParamId::AltitudeMm];  // every range fits its member (params.hpp)
  speed_mm_s_ = static_cast<uint16_t>(p[ParamId::SpeedMmS]);
  accel_mm_s2_ = static_cast<uint16_t>(p[ParamId::AccelMmS2]);
  waypoints_ = nullptr;
  segment_valid_ = false;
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
      reps_ = waypoints->size();
      uint32_t duration = 0;
      for (uint8_t i = 0; i < reps_; ++i) {
        MotionProfile m;
        int16_t d[3];
        if (!segment(i, &m, d)) {
          waypoints_ = nullptr;
          return PlanResult::TooLong;
        }
        const uint32_t step =
            m.duration_us() + static_cast<uint32_t>((*waypoints)[i].hold_ms) * 1000u;
        if (step > kMaxDurationUs - duration) {
          waypoints_ = nullptr;
          return PlanResult::TooLong;
        }
        duration += step;
        segment_end_us_[i] = duration;
      }
      duration_us_ = duration;
      return PlanResult::Ok;
    }
  }
  if (reps_ == 0 || size_a_mm_ < 2 ||
      (shape_ == msg::TrajectoryShape::FigureEight && size_b_mm_ == 0))
    return PlanResult::BadParams;
  if (passes == 1) {
    if (lap_q8_ > 0x7FFFFFFFu / reps_) return PlanResult::TooLong;
    length_q8 = lap_q8_ * reps_;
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
  const uint32_t k = t_us / pass_us_;
  const uint32_t s = profile_.at(t_us - k * pass_us_);
  p.xy_q8[1] = static_cast<int32_t>((k & 1u) == 0 ? s : profile_.length_q8() - s);
  p.repetition = static_cast<uint8_t>(k);
  return p;
}

Trajectory::Pose Trajectory::round_figure(uint32_t t_us) const {
  Pose p = rest_pose(0);
  const uint32_t s = profile_.at(t_us);
  // Path angle: whole laps, then the fraction of the current lap as a binary angle.
  const uint32_t lap = s / lap_q8_;
  p.repetition = static_cast<uint8_t>(lap >= reps_ ? reps_ - 1u : lap);
  const Angle16 th =
      Angle16::from_raw(static_cast<uint16_t>(frac16(s - lap * lap_q8_, lap_q8_) & 0xFFFFu));
  const int32_t sn = sin(th).raw();  // Q14
  if (shape_ == msg::TrajectoryShape::Circle) {
    // (D/2)(cos - 1) and (D/2) sin in Q8 mm: D * Q14 >> 7.
    p.xy_q8[0] = mulq(size_a_mm_, cos(th).raw() - 16384, 7);
    p.xy_q8[1] = mulq(size_a_mm_, sn, 7);
    p.yaw = th;  // radial, outward: the x axis is perpendicular to the circumference
  } else {
    p.xy_q8[1] = mulq(size_a_mm_, sn, 7);                  // (W/2) sin phi
    p.xy_q8[0] = mulq(size_b_mm_, sin(th + th).raw(), 7);  // (H/2) sin 2 phi
  }
  return p;
}

void Trajectory::load_segment(uint8_t i) const {
  if (segment_valid_ && segment_index_ == i) return;
  segment(i, &segment_, seg_d_mm_);
  segment_index_ = i;
  segment_valid_ = true;
}

Trajectory::Pose Trajectory::waypoint(uint32_t t_us) const {
  const WaypointList& list = *waypoints_;
  uint8_t i = 0;
  while (i + 1 < list.size() && t_us >= segment_end_us_[i])
    ++i;
  const uint32_t start = i == 0 ? 0u : segment_end_us_[i - 1];
  load_segment(i);
  const WaypointEntry from = segment_start(list, i, altitude_mm_);
  // Fraction of the segment covered, Q16 (exactly 1 at the end and while holding).
  const uint32_t f = frac16(segment_.at(t_us > start ? t_us - start : 0u), segment_.length_q8());
  Pose p;
  p.repetition = i;
  p.xy_q8[0] = static_cast<int32_t>(from.x_mm) * 256 + mulq(seg_d_mm_[0], f, 8);
  p.xy_q8[1] = static_cast<int32_t>(from.y_mm) * 256 + mulq(seg_d_mm_[1], f, 8);
  p.alt_mm = static_cast<int16_t>(from.alt_mm + mulq(seg_d_mm_[2], f, 16));
  p.yaw = list[i].yaw;  // the yaw loop turns to it at its rate limit
  return p;
}

}  // namespace leader
}  // namespace tandem
