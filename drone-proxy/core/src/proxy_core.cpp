#include "tandem/proxy/proxy_core.hpp"

#include <algorithm>

#include "tandem/ardrone/at_commands.hpp"
#include "tandem/ardrone/navstate_conversion.hpp"

namespace tandem::proxy {

namespace {
// Room kept in every datagram for REF + PCMD (about 70 bytes each at most).
constexpr size_t kPeriodicReserve = 160;

size_t estimate(const AtRequest& r) {
  switch (r.kind) {
    case AtRequest::Kind::Config:
      return 32 + r.key.size() + r.value.size() + (r.with_ids ? 64 : 0);
    case AtRequest::Kind::Ctrl:
      return 32;
    default:
      return 24;
  }
}
}  // namespace

ProxyCore::ProxyCore(const ProxyConfig& config, uint64_t now_us)
    : config_(config),
      start_us_(now_us),
      navdata_(config, now_us),
      control_(config, now_us),
      next_at_us_(now_us),
      next_heartbeat_us_(now_us) {
  if (config_.rate_hz > 0)
    min_forward_interval_us_ = static_cast<uint64_t>(1e6 / config_.rate_hz + 0.5);
}

void ProxyCore::on_navdata_datagram(uint64_t now_us, const uint8_t* data, size_t len) {
  const AcceptedNavdata* a = navdata_.on_datagram(now_us, data, len);
  if (a) {
    const ardrone::NavdataPacket& p = *a->packet;
    control_.on_navdata(now_us, p.state, p.has_demo ? p.demo.ctrl_state : 0);
    if (control_.take_adopted_flying())
      log_.push_back(
          "drone found flying at start (a restarted proxy?): REF take-off bit kept, "
          "hovering until a Command");
    forward(*a);
  }
  for (auto& r : navdata_.take_at_requests()) {
    pending_.push_back(std::move(r));
    at_urgent_ = true;
  }
}

void ProxyCore::forward(const AcceptedNavdata& a) {
  const ardrone::NavdataPacket& p = *a.packet;
  if (!p.has_demo) {
    ++stats_.navstate_unconvertible;
    return;
  }
  // Decimate to the configured rate on a fixed schedule (due times advance by the
  // interval, not from the last reception), with 10 % slack: jittery or bunched 200 Hz
  // input still gives 100 Hz on average instead of dropping to every third packet.
  if (min_forward_interval_us_ > 0) {
    const uint64_t slack = min_forward_interval_us_ / 10;
    if (have_forwarded_ && a.rx_us + slack < next_forward_us_) {
      ++stats_.navstate_decimated;
      return;
    }
    const bool on_schedule =
        have_forwarded_ && a.rx_us < next_forward_us_ + min_forward_interval_us_;
    next_forward_us_ = (on_schedule ? next_forward_us_ : a.rx_us) + min_forward_interval_us_;
  }
  msg::NavState nav;
  const uint64_t t = a.has_drone_time ? a.drone_time_us : a.rx_us;
  if (!ardrone::to_navstate(p.state, p.sequence, p.demo, static_cast<uint32_t>(t),
                            !a.has_drone_time, &nav)) {
    ++stats_.navstate_unconvertible;
    return;
  }
  uint8_t frame[frame::kMaxEncoded];
  const uint8_t n = sender_.encode(nav, frame, sizeof frame);
  if (n == 0) return;
  serial_.push_navstate(frame, n, a.rx_us);
  have_forwarded_ = true;
  ++stats_.navstate_queued;
}

void ProxyCore::on_serial_bytes(uint64_t now_us, const uint8_t* data, size_t len) {
  for (size_t i = 0; i < len; ++i) {
    if (!receiver_.push(data[i])) continue;
    if (receiver_.id() != static_cast<uint8_t>(msg::MsgId::Command)) continue;
    msg::Command c;
    if (!receiver_.decode(c)) continue;
    ++stats_.commands_ok;
    if (!control_.on_command(now_us, c, navdata_.last_drone_state(), navdata_.has_drone_state()))
      log_.push_back(std::string("command: ") + control_.refusal());
    at_urgent_ = true;
  }
}

void ProxyCore::send_text(msg::Severity s, const std::string& text) {
  msg::Text t;
  t.severity = s;
  t.text.assign(text.c_str());
  uint8_t frame[frame::kMaxEncoded];
  const uint8_t n = sender_.encode(t, frame, sizeof frame);
  if (n) serial_.push_other(frame, n);
}

void ProxyCore::send_heartbeat(uint64_t now_us) {
  msg::Heartbeat h;
  h.protocol_version = msg::kProtocolVersion;
  h.node = msg::NodeId::Proxy;
  h.uptime_ms = Milliseconds32::from_raw(static_cast<uint32_t>((now_us - start_us_) / 1000));
  h.failsafe = control_.failsafe();
  h.failsafe_cause = control_.failsafe_cause();
  h.rx_frames_ok = receiver_.frame_stats().frames_ok;
  h.rx_errors = receiver_.errors();
  h.tx_dropped = static_cast<uint16_t>(serial_.dropped());
  uint8_t frame[frame::kMaxEncoded];
  const uint8_t n = sender_.encode(h, frame, sizeof frame);
  if (n) serial_.push_other(frame, n);
  ++stats_.heartbeats;
  next_heartbeat_us_ = now_us + config_.heartbeat_interval_ms * 1000ull;
}

void ProxyCore::build_at(uint64_t now_us) {
  ardrone::AtBatch b(&at_seq_);
  size_t used = 0;
  for (; used < pending_.size(); ++used) {
    const AtRequest& r = pending_[used];
    if (b.size() + estimate(r) + kPeriodicReserve > ardrone::kAtDatagramMax) break;
    switch (r.kind) {
      case AtRequest::Kind::Config:
        if (r.with_ids)
          b.config_ids(config_.session_id, config_.profile_id, config_.application_id);
        b.config(r.key, r.value);
        break;
      case AtRequest::Kind::Ctrl:
        b.ctrl(r.mode, r.arg);
        break;
      case AtRequest::Kind::Ftrim:
        b.ftrim();
        break;
      case AtRequest::Kind::Comwdg:
        b.comwdg();
        break;
    }
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(used));
  if (control_.take_flat_trim()) b.ftrim();
  const DroneCommand d = control_.current(navdata_.last_drone_state());
  if (d.send_ref) b.ref(d.ref);
  b.pcmd(d.pcmd_flag, d.roll, d.pitch, d.gaz, d.yaw);
  stats_.at_commands += static_cast<uint32_t>(b.count());
  ++stats_.at_datagrams;
  at_out_.push_back(b.text());
  // A slow consumer must not make this grow: the newest datagrams matter.
  while (at_out_.size() > 4)
    at_out_.pop_front();
  next_at_us_ = now_us + config_.at_interval_ms * 1000ull;
  at_urgent_ = !pending_.empty();
}

void ProxyCore::tick(uint64_t now_us) {
  navdata_.tick(now_us);
  control_.tick(now_us);
  for (auto& r : navdata_.take_at_requests()) {
    pending_.push_back(std::move(r));
    at_urgent_ = true;
  }
  bool failsafe_changed = false;
  for (const FailsafeEvent& e : control_.take_events()) {
    log_.push_back(e.text);
    const bool ended = e.level == msg::FailsafeLevel::None;
    send_text(ended ? msg::Severity::Info : msg::Severity::Warning,
              ended ? std::string("failsafe ended")
                    : std::string("failsafe ") + to_string(e.level) + ": " + to_string(e.cause));
    failsafe_changed = true;
  }
  if (failsafe_changed || now_us >= next_heartbeat_us_) send_heartbeat(now_us);
  if (at_urgent_ || now_us >= next_at_us_) build_at(now_us);
}

bool ProxyCore::take_at_datagram(std::string* out) {
  if (at_out_.empty()) return false;
  *out = std::move(at_out_.front());
  at_out_.pop_front();
  return true;
}

std::vector<std::string> ProxyCore::take_log() {
  std::vector<std::string> out = navdata_.take_log();
  out.insert(out.end(), log_.begin(), log_.end());
  log_.clear();
  return out;
}

uint64_t ProxyCore::next_deadline_us() const {
  uint64_t d = std::min(
      {next_at_us_, navdata_.next_deadline_us(), control_.next_deadline_us(), next_heartbeat_us_});
  if (at_urgent_) d = 0;
  return d;
}

}  // namespace tandem::proxy
