// Builds navdata datagrams (header, options, checksum) exactly as the drone lays them
// out. Used by the emulator and by tests that synthesise packets.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tandem/ardrone/navdata_options.hpp"
#include "tandem/ardrone/navdata_types.hpp"

namespace tandem::ardrone {

class NavdataWriter {
 public:
  NavdataWriter(uint32_t state, uint32_t sequence, uint32_t vision_defined = 0);

  void demo(const DemoOption& d);
  void time(TimeOption t);
  void raw_measures(const RawMeasures& m);
  void phys_measures(const PhysMeasures& m);
  void euler_angles(const EulerAngles& e);
  void altitude(const Altitude& a);
  void watchdog(int32_t v);
  void wifi(uint32_t link_quality);
  // vision_detect with no detection: nb_detected 0, every table entry zero.
  void vision_detect_none();
  // Any option: tag, then `payload` (the size field is payload size + 4).
  void raw_option(uint16_t tag, const uint8_t* payload, size_t len);
  // Appends the checksum option and returns the datagram.
  std::vector<uint8_t> finish();

 private:
  void begin(uint16_t tag, uint16_t size);
  void u16(uint16_t v);
  void u32(uint32_t v);
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  void f32(float v);
  void zeros(size_t n) { buf_.insert(buf_.end(), n, 0); }
  std::vector<uint8_t> buf_;
};

}  // namespace tandem::ardrone
