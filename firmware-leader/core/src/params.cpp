#include "tandem/leader/params.hpp"

#include "tandem/leader/flash_table.hpp"

namespace tandem {
namespace leader {

namespace {
// min, max, default per parameter, in flash.
const int16_t kLimits[kParamCount][3] TANDEM_FLASH = {
#define TANDEM_X_PARAM_LIMITS(id, name, unit, min, max, def, doc) {min, max, def},
    TANDEM_LEADER_PARAMS(TANDEM_X_PARAM_LIMITS)
#undef TANDEM_X_PARAM_LIMITS
};

constexpr uint16_t kValuesAt = 4;
constexpr uint16_t kCrcAt = kParamImageSize - 2;

// Writes bytes in order and keeps the running CRC.
class ImageWriter {
 public:
  explicit ImageWriter(ParamStorage& s) : s_(s) {}
  void byte(uint8_t b) {
    crc_ = crc16_byte(crc_, b);
    s_.write(at_++, b);
  }
  void u16(uint16_t v) {
    byte(static_cast<uint8_t>(v & 0xFFu));
    byte(static_cast<uint8_t>(v >> 8));
  }
  void i16(int16_t v) { u16(static_cast<uint16_t>(v)); }
  uint16_t crc() const { return crc_; }

 private:
  ParamStorage& s_;
  uint16_t at_ = 0;
  uint16_t crc_ = kCrc16Init;
};

class ImageReader {
 public:
  explicit ImageReader(ParamStorage& s) : s_(s) {}
  uint8_t byte() {
    const uint8_t b = s_.read(at_++);
    crc_ = crc16_byte(crc_, b);
    return b;
  }
  uint16_t u16() {
    const uint16_t lo = byte();
    return static_cast<uint16_t>(lo | static_cast<uint16_t>(static_cast<uint16_t>(byte()) << 8));
  }
  int16_t i16() { return static_cast<int16_t>(u16()); }
  uint16_t crc() const { return crc_; }

 private:
  ParamStorage& s_;
  uint16_t at_ = 0;
  uint16_t crc_ = kCrc16Init;
};

// A RAM buffer as storage (host tools and tests).
class BufferStorage final : public ParamStorage {
 public:
  explicit BufferStorage(uint8_t* buf) : buf_(buf), cbuf_(buf) {}
  explicit BufferStorage(const uint8_t* buf) : buf_(nullptr), cbuf_(buf) {}
  uint8_t read(uint16_t a) override { return a < kParamImageSize ? cbuf_[a] : 0xFF; }
  void write(uint16_t a, uint8_t v) override {
    if (buf_ != nullptr && a < kParamImageSize) buf_[a] = v;
  }

 private:
  uint8_t* buf_;
  const uint8_t* cbuf_;
};
}  // namespace

int16_t Params::min(uint8_t index) {
  return index < kParamCount ? flash_i16(&kLimits[index][0]) : 0;
}
int16_t Params::max(uint8_t index) {
  return index < kParamCount ? flash_i16(&kLimits[index][1]) : 0;
}
int16_t Params::default_value(uint8_t index) {
  return index < kParamCount ? flash_i16(&kLimits[index][2]) : 0;
}

void Params::set_defaults() {
  for (uint8_t i = 0; i < kParamCount; ++i)
    values_[i] = default_value(i);
}

msg::ParamStatus Params::set(uint8_t index, int32_t value) {
  if (index >= kParamCount) return msg::ParamStatus::UnknownIndex;
  if (value < min(index) || value > max(index)) return msg::ParamStatus::OutOfRange;
  values_[index] = static_cast<int16_t>(value);
  return msg::ParamStatus::Ok;
}

void Params::save(ParamStorage& storage) const {
  ImageWriter w(storage);
  w.byte(kParamLayoutVersion);
  w.byte(kParamCount);
  w.u16(kParamTableCrc);
  for (uint8_t i = 0; i < kParamCount; ++i)
    w.i16(values_[i]);
  w.u16(w.crc());
}

bool Params::load(ParamStorage& storage) {
  ImageReader r(storage);
  bool ok = r.byte() == kParamLayoutVersion && r.byte() == kParamCount && r.u16() == kParamTableCrc;
  for (uint8_t i = 0; ok && i < kParamCount; ++i) {
    const int16_t v = r.i16();
    ok = v >= min(i) && v <= max(i);
    values_[i] = v;
  }
  static_assert(kValuesAt + 2 * kParamCount == kCrcAt, "image layout");
  const uint16_t crc = r.crc();
  ok = ok && r.u16() == crc;
  // Never a partly loaded or unchecked set: anything wrong means the defaults.
  if (!ok) set_defaults();
  return ok;
}

void Params::to_image(uint8_t* out) const {
  BufferStorage s(out);
  save(s);
}

bool Params::from_image(const uint8_t* in) {
  BufferStorage s(in);
  return load(s);
}

}  // namespace leader
}  // namespace tandem
