#include "tandem/proxy/navdata_client.hpp"

#include <algorithm>

#include "tandem/ardrone/at_commands.hpp"

namespace tandem::proxy {

using ardrone::NavdataError;
namespace st = ardrone::state;

namespace {
constexpr uint64_t kTimeModulusUs = 2048ull * 1000000ull;  // time option wraps at 2048 s
}

const char* to_string(LinkState s) {
  switch (s) {
    case LinkState::Waking:
      return "waking";
    case LinkState::Configuring:
      return "configuring";
    case LinkState::Streaming:
      return "streaming";
  }
  return "?";
}

NavdataClient::NavdataClient(const ProxyConfig& config, uint64_t now_us) : config_(config) {
  if (config_.navdata_demo) {
    steps_.push_back({"general:navdata_demo", "TRUE", false});
    const uint32_t mask =
        ardrone::option_bit(ardrone::tag::kDemo) | ardrone::option_bit(ardrone::tag::kTime);
    steps_.push_back({"general:navdata_options", std::to_string(mask), false});
  } else {
    steps_.push_back({"general:navdata_demo", "FALSE", false});
  }
  for (const auto& [k, v] : config_.drone_config)
    steps_.push_back({k, v, config_.config_ids && !is_common_config_key(k)});
  restart(now_us, "start");
}

void NavdataClient::restart(uint64_t now_us, const std::string& why) {
  state_ = LinkState::Waking;
  wake_pending_ = true;
  last_wake_us_ = now_us;
  have_seq_ = false;
  have_time_ = false;
  ++stats_.handshakes;
  log("navdata: waking the drone (" + why + ")");
}

void NavdataClient::begin_configuring(uint64_t now_us) {
  state_ = LinkState::Configuring;
  step_ = 0;
  phase_since_us_ = now_us;
  if (have_state_ && (last_state_ & st::kCommandAck) != 0) {
    // A stale ACK from an earlier client would be taken for ours: clear it first.
    pre_clear_ = true;
    phase_ = StepPhase::WaitAckClear;
    at_.push_back({AtRequest::Kind::Ctrl, {}, {}, false, ardrone::kCtrlAckControl, 0});
  } else {
    pre_clear_ = false;
  }
  log("navdata: stream up, configuring (" + std::to_string(steps_.size()) + " settings)");
  if (!pre_clear_) send_step(now_us);
}

void NavdataClient::send_step(uint64_t now_us) {
  const Step& s = steps_[step_];
  at_.push_back({AtRequest::Kind::Config, s.key, s.value, s.with_ids, 0, 0});
  phase_ = StepPhase::WaitAck;
  phase_since_us_ = now_us;
  if (config_.verbose) log("navdata: AT*CONFIG \"" + s.key + "\" = \"" + s.value + "\"");
}

void NavdataClient::advance_handshake(uint64_t now_us, uint32_t state) {
  const bool ack = (state & st::kCommandAck) != 0;
  if (phase_ == StepPhase::WaitAck && ack) {
    at_.push_back({AtRequest::Kind::Ctrl, {}, {}, false, ardrone::kCtrlAckControl, 0});
    phase_ = StepPhase::WaitAckClear;
    phase_since_us_ = now_us;
  } else if (phase_ == StepPhase::WaitAckClear && !ack) {
    if (pre_clear_) {
      pre_clear_ = false;
    } else {
      ++step_;
    }
    if (step_ >= steps_.size()) {
      state_ = LinkState::Streaming;
      log(std::string("navdata: streaming (") + (config_.navdata_demo ? "demo" : "full") +
          " navdata)");
      return;
    }
    send_step(now_us);
  }
}

const AcceptedNavdata* NavdataClient::on_datagram(uint64_t now_us, const uint8_t* data,
                                                  size_t len) {
  ++stats_.datagrams;
  const NavdataError err = ardrone::parse_navdata(data, len, &packet_);
  if (err != NavdataError::None) {
    ++stats_.rejected;
    const auto i = static_cast<size_t>(err);
    if (i < std::size(stats_.rejected_by_cause)) ++stats_.rejected_by_cause[i];
    if (config_.verbose)
      log("navdata: rejected " + std::to_string(len) + "-byte datagram: " + to_string(err));
    return nullptr;
  }
  const uint32_t s = packet_.state;
  const bool bootstrap = (s & st::kNavdataBootstrap) != 0;
  const bool was_com_lost = have_state_ && (last_state_ & st::kComLost) != 0;
  have_state_ = true;
  last_state_ = s;
  if ((s & st::kComWatchdog) != 0) {
    // The drone's 50 ms watchdog fired: the SDK restarts its sequence tracking and resets
    // the watchdog with AT*COMWDG (not while in bootstrap).
    ++stats_.comwdg;
    have_seq_ = false;
    const bool pending = std::any_of(at_.begin(), at_.end(), [](const AtRequest& r) {
      return r.kind == AtRequest::Kind::Comwdg;
    });
    if (!bootstrap && !pending) at_.push_back({AtRequest::Kind::Comwdg, {}, {}, false, 0, 0});
  }
  if (bootstrap && state_ == LinkState::Streaming) {
    have_seq_ = false;
    have_time_ = false;
    log("navdata: drone back in bootstrap mode (restarted?): reconfiguring");
    begin_configuring(now_us);
  }
  if (have_seq_ && packet_.sequence <= last_seq_) {
    ++stats_.stale;
    return nullptr;
  }
  have_seq_ = true;
  last_seq_ = packet_.sequence;
  last_accept_us_ = now_us;
  ++stats_.accepted;

  if (state_ == LinkState::Waking) {
    begin_configuring(now_us);
  } else if (state_ == LinkState::Configuring) {
    advance_handshake(now_us, s);
  } else if ((s & st::kComLost) != 0 && !was_com_lost) {
    log("navdata: drone reports com lost: re-handshaking");
    restart(now_us, "com lost");
    wake_pending_ = true;
  }

  accepted_ = AcceptedNavdata{};
  accepted_.rx_us = now_us;
  accepted_.packet = &packet_;
  if (packet_.has_time) {
    const uint64_t t = packet_.time.to_us() % kTimeModulusUs;
    if (!have_time_) {
      unwrapped_time_us_ = t;
      have_time_ = true;
    } else {
      unwrapped_time_us_ += (t + kTimeModulusUs - last_time_mod_us_) % kTimeModulusUs;
    }
    last_time_mod_us_ = t;
    accepted_.drone_time_us = unwrapped_time_us_;
    accepted_.has_drone_time = true;
  }
  return &accepted_;
}

void NavdataClient::tick(uint64_t now_us) {
  if (state_ == LinkState::Waking) {
    if (now_us - last_wake_us_ >= config_.wake_interval_ms * 1000ull) {
      wake_pending_ = true;
      last_wake_us_ = now_us;
    }
    return;
  }
  if (now_us - last_accept_us_ >= config_.navdata_timeout_ms * 1000ull) {
    restart(now_us, "no navdata for " + std::to_string(config_.navdata_timeout_ms) + " ms");
    return;
  }
  if (state_ == LinkState::Configuring &&
      now_us - phase_since_us_ >= config_.ack_timeout_ms * 1000ull) {
    if (phase_ == StepPhase::WaitAck) {
      if (config_.verbose) log("navdata: no ACK, repeating AT*CONFIG");
      send_step(now_us);
    } else {
      if (config_.verbose) log("navdata: ACK still set, repeating AT*CTRL");
      at_.push_back({AtRequest::Kind::Ctrl, {}, {}, false, ardrone::kCtrlAckControl, 0});
      phase_since_us_ = now_us;
    }
  }
}

uint64_t NavdataClient::next_deadline_us() const {
  if (state_ == LinkState::Waking) return last_wake_us_ + config_.wake_interval_ms * 1000ull;
  uint64_t d = last_accept_us_ + config_.navdata_timeout_ms * 1000ull;
  if (state_ == LinkState::Configuring)
    d = std::min<uint64_t>(d, phase_since_us_ + config_.ack_timeout_ms * 1000ull);
  return d;
}

bool NavdataClient::take_wake_request() {
  const bool w = wake_pending_;
  wake_pending_ = false;
  return w;
}

std::vector<AtRequest> NavdataClient::take_at_requests() {
  std::vector<AtRequest> out;
  out.swap(at_);
  return out;
}

std::vector<std::string> NavdataClient::take_log() {
  std::vector<std::string> out;
  out.swap(log_);
  return out;
}

}  // namespace tandem::proxy
