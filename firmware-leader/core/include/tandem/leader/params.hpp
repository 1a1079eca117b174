// The leader's parameters: one X-macro list gives every parameter its index (the
// position in the list, stable), name (with its unit), unit, range, compiled default
// and description. Values are integers in the parameter's unit; every range fits int16
// (cheap on the AVR), the wire carries int32. The ranges are enforced
// on every write (ParamSet, EEPROM load), so the firmware never runs on a value
// outside them. docs/firmware.md has the generated table (`tandem param table`).
//
// Append new parameters at the end and bump kParamLayoutVersion when an existing
// parameter's meaning, unit or index changes.
#pragma once

#include <stdint.h>

#include "tandem/crc16.hpp"
#include "tandem/messages.hpp"

namespace tandem {
namespace leader {

// The shape parameter takes the schema's TrajectoryShape values: its range and description
// come from that list ("figure: 0=Hover 1=Line ...").
#define TANDEM_X_SHAPE_TEXT(name, value, doc) " " #value "=" #name
#define TANDEM_X_SHAPE_ONE(name, value, doc) +1
#define TANDEM_LEADER_SHAPE_MAX ((0 TANDEM_ENUM_TrajectoryShape(TANDEM_X_SHAPE_ONE)) - 1)
#define TANDEM_LEADER_SHAPE_DOC "figure:" TANDEM_ENUM_TrajectoryShape(TANDEM_X_SHAPE_TEXT)

// X(Id, name, unit, min, max, default, description)
#define TANDEM_LEADER_PARAMS(X)                                                                  \
  X(Shape, shape, "enum", 0, TANDEM_LEADER_SHAPE_MAX, 1, TANDEM_LEADER_SHAPE_DOC)                \
  X(SpeedMmS, speed_mm_s, "mm/s", 50, 2000, 500, "cruise speed along the figure")                \
  X(AccelMmS2, accel_mm_s2, "mm/s^2", 50, 2000, 400, "peak acceleration of start/brake ramps")   \
  X(LineLengthMm, line_length_mm, "mm", 100, 10000, 1500, "line: length L (paper: 1.5 m)")       \
  X(LineCycles, line_cycles, "1", 1, 50, 6, "line: back-and-forth cycles N (paper: 6)")          \
  X(CircleDiameterMm, circle_diameter_mm, "mm", 200, 10000, 2000, "circle: diameter D (2 m)")    \
  X(CircleRounds, circle_rounds, "1", 1, 50, 5, "circle: rounds N (paper: 5)")                   \
  X(EightLengthMm, eight_length_mm, "mm", 200, 10000, 2000, "figure-eight: extent along y")      \
  X(EightWidthMm, eight_width_mm, "mm", 100, 10000, 1000, "figure-eight: extent along x")        \
  X(EightRounds, eight_rounds, "1", 1, 50, 3, "figure-eight: rounds")                            \
  X(HoverTimeS, hover_time_s, "s", 0, 600, 10, "hover: time at the point")                       \
  X(AltitudeMm, altitude_mm, "mm", 300, 2500, 1000, "flight height above ground")                \
  X(SettleTimeMs, settle_time_ms, "ms", 0, 30000, 3000, "hover before and after the figure")     \
  X(AutoStartDelayS, auto_start_delay_s, "s", 0, 600, 0,                                         \
    "start after this long on the ground with link up; 0 = wait for MissionControl Start")       \
  X(TakeoffTimeoutMs, takeoff_timeout_ms, "ms", 2000, 30000, 10000,                              \
    "take-off must be reported done within this")                                                \
  X(FlatTrimTimeMs, flat_trim_time_ms, "ms", 0, 5000, 300, "send flat trim this long (ground)")  \
  X(StaleHoverMs, stale_hover_ms, "ms", 50, 1000, 200, "NavState older than this: hover")        \
  X(StaleLandMs, stale_land_ms, "ms", 200, 5000, 1000, "NavState older than this: land")         \
  X(BatteryMinPct, battery_min_pct, "%", 0, 100, 20, "land below this charge; no start below")   \
  X(FailsafeHoverMs, failsafe_hover_ms, "ms", 0, 10000, 2000,                                    \
    "hover this long before landing (abort, reset in flight)")                                   \
  X(PosKpMmS2PerM, pos_kp_mm_s2_per_m, "mm/s^2 per m", 0, 10000, 1500, "position P gain")        \
  X(PosKdMmS2PerMS, pos_kd_mm_s2_per_m_s, "mm/s^2 per m/s", 0, 10000, 2000, "velocity (D) gain") \
  X(FfDragMmS2PerMS, ff_drag_mm_s2_per_m_s, "mm/s^2 per m/s", 0, 5000, 580,                      \
    "velocity feed-forward (drag compensation)")                                                 \
  X(EulerAngleMaxMrad, euler_angle_max_mrad, "mrad", 52, 524, 209,                               \
    "the drone's control:euler_angle_max (full-scale roll/pitch)")                               \
  X(TiltLimitPct, tilt_limit_pct, "%", 5, 100, 60, "roll/pitch command limit")                   \
  X(YawKpMradSPerRad, yaw_kp_mrad_s_per_rad, "mrad/s per rad", 0, 10000, 1500, "yaw P gain")     \
  X(YawRateMaxMradS, yaw_rate_max_mrad_s, "mrad/s", 500, 6110, 1745,                             \
    "the drone's control:control_yaw (full-scale yaw rate)")                                     \
  X(YawLimitPct, yaw_limit_pct, "%", 5, 100, 60, "yaw-rate command limit")                       \
  X(AltKpMmSPerM, alt_kp_mm_s_per_m, "mm/s per m", 0, 5000, 1000, "altitude P gain")             \
  X(VzMaxMmS, vz_max_mm_s, "mm/s", 200, 2000, 700,                                               \
    "the drone's control:control_vz_max (full-scale gaz)")                                       \
  X(GazLimitPct, gaz_limit_pct, "%", 5, 100, 60, "gaz command limit")                            \
  X(StatusPeriodMs, status_period_ms, "ms", 20, 10000, 100, "TrajectoryStatus period")           \
  X(HeartbeatPeriodMs, heartbeat_period_ms, "ms", 100, 10000, 1000, "Heartbeat period")          \
  X(CommandPeriodMs, command_period_ms, "ms", 20, 200, 50,                                       \
    "resend the command this often while no NavState arrives")                                   \
  X(PosKiMmS3PerM, pos_ki_mm_s3_per_m, "mm/s^3 per m", 0, 5000, 300,                             \
    "position integral (I) gain: mm/s^2 of acceleration per m s of error")                       \
  X(PosILimitMmS2, pos_i_limit_mm_s2, "mm/s^2", 0, 2000, 500,                                    \
    "anti-windup: largest acceleration the integral commands")

enum class ParamId : uint8_t {
#define TANDEM_X_PARAM_ID(id, name, unit, min, max, def, doc) id,
  TANDEM_LEADER_PARAMS(TANDEM_X_PARAM_ID)
#undef TANDEM_X_PARAM_ID
      Count
};

constexpr uint8_t kParamCount = static_cast<uint8_t>(ParamId::Count);

// Each parameter's maximum as a compile-time constant (param_max::SpeedMmS ...), for
// static range arguments in the code that uses them.
namespace param_max {
#define TANDEM_X_PARAM_MAX(id, name, unit, min, max, def, doc) constexpr int32_t id = max;
TANDEM_LEADER_PARAMS(TANDEM_X_PARAM_MAX)
#undef TANDEM_X_PARAM_MAX
}  // namespace param_max
// Version of the EEPROM image layout (below).
constexpr uint8_t kParamLayoutVersion = 1;

namespace detail {
constexpr uint16_t crc_text(uint16_t crc, const char* s) {
  while (*s != '\0') {
    crc = crc16_update(crc, static_cast<uint8_t>(*s));
    ++s;
  }
  return crc16_update(crc, 0);
}
constexpr uint16_t crc_i16(uint16_t crc, int16_t v) {
  const uint16_t u = static_cast<uint16_t>(v);
  return crc16_update(crc16_update(crc, static_cast<uint8_t>(u & 0xFFu)),
                      static_cast<uint8_t>(u >> 8));
}
// Every range must fit the int16 storage.
constexpr bool fits16(long v) {
  return v >= -32768 && v <= 32767;
}
constexpr uint16_t param_table_crc() {
  uint16_t c = kCrc16Init;
#define TANDEM_X_PARAM_CRC(id, name, unit, min, max, def, doc) \
  c = crc_text(c, #name);                                      \
  c = crc_text(c, unit);                                       \
  c = crc_i16(c, min);                                         \
  c = crc_i16(c, max);                                         \
  c = crc_i16(c, def);
  TANDEM_LEADER_PARAMS(TANDEM_X_PARAM_CRC)
#undef TANDEM_X_PARAM_CRC
  return c;
}
}  // namespace detail

#define TANDEM_X_PARAM_FITS(id, name, unit, min, max, def, doc)                         \
  static_assert(detail::fits16(min) && detail::fits16(max) && min <= def && def <= max, \
                "parameter " #name ": range and default must fit int16");
TANDEM_LEADER_PARAMS(TANDEM_X_PARAM_FITS)
#undef TANDEM_X_PARAM_FITS

// CRC-16 of the table (names, units, ranges, defaults), computed at compile time: the
// ParamValue's table_crc, and part of the EEPROM image, so a firmware with a different
// table never loads another's values.
constexpr uint16_t kParamTableCrc = detail::param_table_crc();

// EEPROM image:  version u8 | count u8 | table_crc u16 | value i16 x count | crc16 u16
// (little-endian; crc16 = CRC-16/CCITT-FALSE over everything before it).
constexpr uint16_t kParamImageSize = 4 + 2 * kParamCount + 2;

// Byte-addressed persistent storage (the AVR's EEPROM). The image lives at address 0.
class ParamStorage {
 public:
  virtual uint8_t read(uint16_t address) = 0;
  virtual void write(uint16_t address, uint8_t value) = 0;

 protected:
  ~ParamStorage() = default;
};

class Params {
 public:
  struct Zeroed {};
  Params() { set_defaults(); }
  // All zero until set_defaults() or load(): lets an owner be constant-initialised (no
  // constructor code; on the AVR the application object then simply lives in .bss).
  constexpr explicit Params(Zeroed) : values_() {}
  void set_defaults();
  int16_t operator[](ParamId id) const { return values_[static_cast<uint8_t>(id)]; }
  int16_t get(uint8_t index) const { return index < kParamCount ? values_[index] : 0; }
  // Range-checked write: Ok, UnknownIndex or OutOfRange (the value is then unchanged).
  msg::ParamStatus set(uint8_t index, int32_t value);

  static int16_t min(uint8_t index);
  static int16_t max(uint8_t index);
  static int16_t default_value(uint8_t index);

  // Writes the image (streamed: no image-sized buffer on the AVR).
  void save(ParamStorage& storage) const;
  // True when version, count, table CRC, image CRC and every value's range check out;
  // otherwise false and the compiled defaults (never a partly loaded set).
  bool load(ParamStorage& storage);
  // The same on a kParamImageSize-byte buffer.
  void to_image(uint8_t* out) const;
  bool from_image(const uint8_t* in);

 private:
  int16_t values_[kParamCount];
};

}  // namespace leader
}  // namespace tandem
