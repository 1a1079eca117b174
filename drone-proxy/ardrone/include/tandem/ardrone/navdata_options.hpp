// Navdata option tags, their wire sizes (SDK navdata_common.h, packed little-endian,
// size includes the 4-byte tag/size header) and the decoded form of the options the
// proxy and `tandem navdump` understand. Units exactly as on the wire.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tandem::ardrone {

namespace tag {
constexpr uint16_t kDemo = 0;
constexpr uint16_t kTime = 1;
constexpr uint16_t kRawMeasures = 2;
constexpr uint16_t kPhysMeasures = 3;
constexpr uint16_t kGyrosOffsets = 4;
constexpr uint16_t kEulerAngles = 5;
constexpr uint16_t kReferences = 6;
constexpr uint16_t kTrims = 7;
constexpr uint16_t kRcReferences = 8;
constexpr uint16_t kPwm = 9;
constexpr uint16_t kAltitude = 10;
constexpr uint16_t kVisionRaw = 11;
constexpr uint16_t kVisionOf = 12;
constexpr uint16_t kVision = 13;
constexpr uint16_t kVisionPerf = 14;
constexpr uint16_t kTrackersSend = 15;
constexpr uint16_t kVisionDetect = 16;
constexpr uint16_t kWatchdog = 17;
constexpr uint16_t kAdcDataFrame = 18;
constexpr uint16_t kVideoStream = 19;
constexpr uint16_t kGames = 20;
constexpr uint16_t kPressureRaw = 21;
constexpr uint16_t kMagneto = 22;
constexpr uint16_t kWindSpeed = 23;
constexpr uint16_t kKalmanPressure = 24;
constexpr uint16_t kHdVideoStream = 25;
constexpr uint16_t kWifi = 26;
constexpr uint16_t kGps = 27;
constexpr uint16_t kChecksum = 0xFFFF;
}  // namespace tag

// Bit of `general:navdata_options` that requests option `t` (1 << tag).
constexpr uint32_t option_bit(uint16_t t) {
  return t < 32 ? (1u << t) : 0u;
}

// Name of a documented tag ("demo", "raw_measures", ...), or nullptr for an unknown one.
const char* option_name(uint16_t t);
// Wire size (header included) of a documented tag in SDK 2.0.1, 0 if unknown or variable
// (tag 27 is 12 bytes on old firmware and 216 on 2.4.8).
uint16_t option_wire_size(uint16_t t);

// Wire sizes of the options this library decodes or writes.
constexpr uint16_t kDemoSize = 148;
constexpr uint16_t kTimeSize = 8;
constexpr uint16_t kRawMeasuresSize = 52;
constexpr uint16_t kPhysMeasuresSize = 46;
constexpr uint16_t kGyrosOffsetsSize = 16;
constexpr uint16_t kEulerAnglesSize = 12;
constexpr uint16_t kTrimsSize = 16;
constexpr uint16_t kAltitudeSize = 56;
constexpr uint16_t kVisionDetectSize = 328;
constexpr uint16_t kWatchdogSize = 8;
constexpr uint16_t kWifiSize = 8;
constexpr uint16_t kChecksumSize = 8;
constexpr size_t kHeaderSize = 16;

// Option 2: raw sensor readings (ADC counts; vbat in mV).
struct RawMeasures {
  uint16_t raw_accs[3] = {};      // accelerometers x, y, z
  int16_t raw_gyros[3] = {};      // gyrometers x, y, z
  int16_t raw_gyros_110[2] = {};  // 110 deg/s gyrometers x, y
  uint32_t vbat_raw_mv = 0;       // battery voltage
  uint16_t us_debut_echo = 0, us_fin_echo = 0, us_association_echo = 0, us_distance_echo = 0;
  uint16_t us_courbe_temps = 0, us_courbe_valeur = 0, us_courbe_ref = 0;
  uint16_t flag_echo_ini = 0, nb_echo = 0;
  uint32_t sum_echo = 0;
  int32_t alt_temp_raw = 0;
  int16_t gradient = 0;
};

// Option 3: calibrated sensors.
struct PhysMeasures {
  float accs_temp = 0;                                 // accelerometer temperature (sensor units)
  uint16_t gyro_temp = 0;                              // gyro temperature (sensor units)
  float phys_accs[3] = {};                             // accelerations, mg
  float phys_gyros[3] = {};                            // angular rates, deg/s
  uint32_t alim3v3 = 0, vref_epson = 0, vref_idg = 0;  // supply/reference voltages (ADC)
};

// Option 4: gyro offsets (deg/s).
struct GyrosOffsets {
  float offset[3] = {};
};

// Option 5: attitude from the accelerometers alone (millidegrees).
struct EulerAngles {
  float theta_a_mdeg = 0, phi_a_mdeg = 0;
};

// Option 7: trims.
struct Trims {
  float angular_rates_trim_r = 0, euler_angles_trim_theta = 0, euler_angles_trim_phi = 0;
};

// Option 10: altitude estimator (mm, mm/s).
struct Altitude {
  int32_t altitude_vision_mm = 0;
  float altitude_vz_mm_s = 0;
  int32_t altitude_ref_mm = 0;
  int32_t altitude_raw_mm = 0;
  float obs_acc_z = 0, obs_alt = 0;
  float obs_x[3] = {};
  uint32_t obs_state = 0;
  float est_vb[2] = {};
  uint32_t est_state = 0;
};

}  // namespace tandem::ardrone
