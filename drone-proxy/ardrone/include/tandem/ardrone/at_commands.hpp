// AT command codec (SDK at_msgs.h syntax): `AT*NAME=seq[,arg...]\r`, several commands per
// UDP datagram, at most 1024 bytes each, floats sent as the int32 of their IEEE-754 bits.
// The encoder is what the proxy sends; the parser is what the emulator accepts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tandem::ardrone {

constexpr size_t kAtDatagramMax = 1024;  // DG p.36

// AT*REF bit-field: bits 18, 20, 22, 24 and 28 are always set (never send 0: it can
// corrupt the drone's persistent trims).
constexpr uint32_t kRefBase = 0x11540000u;   // 290717696: land / idle
constexpr uint32_t kRefTakeoff = 1u << 9;    // 1: take off / keep flying
constexpr uint32_t kRefEmergency = 1u << 8;  // toggles emergency on its rising edge
constexpr uint32_t ref_bits(bool takeoff, bool emergency) {
  return kRefBase | (takeoff ? kRefTakeoff : 0u) | (emergency ? kRefEmergency : 0u);
}

// AT*PCMD flag bits (ARDRONE_PROGRESSIVE_CMD_FLAG).
constexpr int kPcmdProgressive = 1;  // 0: hover, the four values are ignored
constexpr int kPcmdCombinedYaw = 2;

// AT*CTRL modes (ARDRONE_CONTROL_MODE).
constexpr int kCtrlNoControl = 0;
constexpr int kCtrlCfgGet = 4;
constexpr int kCtrlAckControl = 5;  // clears the command-ACK state bit

// The int32 an AT command carries for float `v` (its IEEE-754 bit pattern).
int32_t at_float(float v);
float at_float_value(int32_t bits);

// One datagram's worth of commands. Every command takes the next number from the shared
// sequence counter (strictly increasing per command); a command that would push the
// datagram past 1024 bytes is refused and consumes no number.
class AtBatch {
 public:
  explicit AtBatch(uint32_t* next_seq) : seq_(next_seq) {}

  bool ref(uint32_t bits);
  bool pcmd(int flag, float roll, float pitch, float gaz, float yaw);
  bool ftrim();
  bool config(std::string_view key, std::string_view value);
  bool config_ids(std::string_view session, std::string_view profile, std::string_view app);
  bool comwdg();
  bool ctrl(int mode, int arg);

  const std::string& text() const { return text_; }
  size_t size() const { return text_.size(); }
  bool empty() const { return text_.empty(); }
  size_t count() const { return count_; }

 private:
  // `body` is everything after "AT*NAME=<seq>"; returns false if it does not fit.
  bool add(const char* name, std::string_view body);
  uint32_t* seq_;
  std::string text_;
  size_t count_ = 0;
};

// ---- parsing (emulator side) --------------------------------------------------------------------

struct AtArg {
  bool is_string = false;
  int64_t number = 0;
  std::string text;
};

struct AtCommand {
  std::string name;  // without "AT*", e.g. "PCMD"
  uint32_t seq = 0;
  std::vector<AtArg> args;  // after the sequence number
  int32_t int_arg(size_t i) const {
    return i < args.size() && !args[i].is_string ? static_cast<int32_t>(args[i].number) : 0;
  }
  std::string str_arg(size_t i) const {
    return i < args.size() && args[i].is_string ? args[i].text : std::string();
  }
};

// Splits a datagram into commands. Malformed commands (no "AT*", no '=', missing or bad
// sequence number, unterminated string, no final CR) are skipped and counted in `errors`.
std::vector<AtCommand> parse_at_datagram(std::string_view datagram, size_t* errors);

}  // namespace tandem::ardrone
