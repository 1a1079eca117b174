// The leader's parameters over its protocol (ParamGet / ParamSet -> ParamValue;
// MissionControl SaveParams / ResetParams -> Ack), as `tandem param` uses them.
#pragma once

#include <cstdint>
#include <string>

#include "tandem/leader_tools/serial_link.hpp"
#include "tandem/link.hpp"
#include "tandem/messages.hpp"

namespace tandem::leader_tools {

class ParamClient {
 public:
  // Each request waits `timeout_ms` for its answer and is sent up to `attempts` times
  // (all of them are idempotent).
  explicit ParamClient(ByteLink& link, int timeout_ms = 300, int attempts = 3);

  // Throw std::runtime_error when no answer comes.
  msg::ParamValue get(uint8_t index);
  msg::ParamValue set(uint8_t index, int32_t value);
  msg::AckStatus control(msg::MissionAction action);

 private:
  template <typename M>
  void send(const M& m);
  // Reads frames until `done` accepts one or the timeout passes.
  template <typename Done>
  bool await(Done done);

  ByteLink& link_;
  int timeout_ms_;
  int attempts_;
  Sender tx_;
  Receiver rx_;
};

// "speed_mm_s" or "1": the parameter's index, or -1.
int resolve_param(const std::string& name_or_index);

// The firmware's table (count and CRC from a ParamValue) is the one this tool knows.
bool same_table(const msg::ParamValue& v);

}  // namespace tandem::leader_tools
