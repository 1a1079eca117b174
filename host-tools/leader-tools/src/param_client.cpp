#include "tandem/leader_tools/param_client.hpp"

#include <chrono>
#include <cstdlib>
#include <stdexcept>

#include "tandem/leader/param_info.hpp"

namespace tandem::leader_tools {

ParamClient::ParamClient(ByteLink& link, int timeout_ms, int attempts)
    : link_(link), timeout_ms_(timeout_ms), attempts_(attempts) {}

template <typename M>
void ParamClient::send(const M& m) {
  uint8_t buf[frame::kMaxEncoded];
  const uint8_t n = tx_.encode(m, buf, sizeof buf);
  link_.write(buf, n);
}

template <typename Done>
bool ParamClient::await(Done done) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + std::chrono::milliseconds(timeout_ms_);
  uint8_t buf[256];
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
    if (left <= 0) return false;
    const size_t n = link_.read(buf, sizeof buf, static_cast<int>(left));
    for (size_t i = 0; i < n; ++i)
      if (rx_.push(buf[i]) && done()) return true;
  }
}

msg::ParamValue ParamClient::get(uint8_t index) {
  msg::ParamGet q;
  q.index = index;
  msg::ParamValue v;
  for (int a = 0; a < attempts_; ++a) {
    send(q);
    if (await([&] { return rx_.decode(v) && v.index == index; })) return v;
  }
  throw std::runtime_error("no answer from the leader (ParamGet " + std::to_string(index) + ")");
}

msg::ParamValue ParamClient::set(uint8_t index, int32_t value) {
  msg::ParamSet q;
  q.index = index;
  q.value = value;
  msg::ParamValue v;
  for (int a = 0; a < attempts_; ++a) {
    send(q);
    if (await([&] { return rx_.decode(v) && v.index == index; })) return v;
  }
  throw std::runtime_error("no answer from the leader (ParamSet " + std::to_string(index) + ")");
}

msg::AckStatus ParamClient::control(msg::MissionAction action) {
  msg::MissionControl q;
  q.action = action;
  msg::Ack ack;
  for (int a = 0; a < attempts_; ++a) {
    const uint8_t seq = tx_.next_seq();
    send(q);
    const bool got = await([&] {
      return rx_.decode(ack) && ack.acked_id == static_cast<uint8_t>(msg::MsgId::MissionControl) &&
             ack.acked_seq == seq;
    });
    if (got) return ack.status;
  }
  throw std::runtime_error("no answer from the leader (MissionControl)");
}

int resolve_param(const std::string& s) {
  if (s.empty()) return -1;
  char* end = nullptr;
  const long i = std::strtol(s.c_str(), &end, 10);
  if (*end == '\0') return i >= 0 && i < leader::kParamCount ? static_cast<int>(i) : -1;
  return leader::find_param(s.c_str());
}

bool same_table(const msg::ParamValue& v) {
  return v.count == leader::kParamCount && v.table_crc == leader::kParamTableCrc;
}

}  // namespace tandem::leader_tools
