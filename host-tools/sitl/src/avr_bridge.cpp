#include "tandem/sitl/avr_bridge.hpp"

#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <deque>

#include "tandem/avrsim/simulator.hpp"
#include "tandem/sitl/child.hpp"
#include "tandem/sitl/impairments.hpp"
#include "tandem/sitl/line_tap.hpp"

namespace tandem::sitl {

namespace {

const char* mission_name(msg::MissionState s) {
  switch (s) {
#define TANDEM_X_NAME(name, value, doc) \
  case msg::MissionState::name:         \
    return #name;
    TANDEM_ENUM_MissionState(TANDEM_X_NAME)
#undef TANDEM_X_NAME
  }
  return "?";
}

double thread_cpu_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

constexpr double kOperatorDelayS = 0.5;  // after the first NavState, as tandem sim does
constexpr double kStartRetryS = 3.0;     // a Start without an Ok Ack is sent again

}  // namespace

struct AvrBridge::Impl {
  AvrBridgeOptions o;
  avrsim::Simulator sim;
  LineTap to_avr, to_proxy;
  Sender operator_tx;
  Random noise_rng;
  std::deque<uint8_t> tx_pending;  // AVR -> pty, not yet taken by the pty
  bool boundary = true;            // the last byte passed to the AVR was a delimiter
  double first_nav_s = -1, start_sent_s = -1;
  int start_seq = -1;
  mutable std::mutex mu;
  AvrSnapshot snap;
  double t0 = 0;

  explicit Impl(AvrBridgeOptions opt)
      : o(std::move(opt)),
        sim(o.elf),
        to_avr(o.ber, o.seed * 2 + 1),
        to_proxy(o.ber, o.seed * 2 + 2),
        noise_rng(o.seed + 77) {
    sim.on_uart_tx([this](uint8_t b) { tx_pending.push_back(b); });
    to_proxy.on_sent([this](Receiver& r) { on_firmware_frame(r); });
  }

  void on_firmware_frame(Receiver& r) {
    msg::TrajectoryStatus st;
    msg::Ack ack;
    std::lock_guard<std::mutex> lock(mu);
    if (r.decode(st)) {
      if (snap.mission_state != mission_name(st.state)) {
        char at[32];
        std::snprintf(at, sizeof at, "@%.1f ", monotonic_s() - t0);
        snap.transitions += std::string(mission_name(st.state)) + at;
      }
      snap.mission_state = mission_name(st.state);
      snap.flying_figure = st.state == msg::MissionState::Fly;
    } else if (r.decode(ack) && ack.acked_id == uint8_t(msg::MsgId::MissionControl) &&
               ack.acked_seq == start_seq && ack.status == msg::AckStatus::Ok) {
      snap.started = true;
    }
  }

  template <typename M>
  void send_operator(const M& m) {
    uint8_t buf[frame::kMaxEncoded];
    const uint8_t n = operator_tx.encode(m, buf, sizeof buf);
    sim.uart_send(buf, n);
  }

  // The operator's part: parameters, then Start, between the proxy's frames.
  void operate(double now) {
    if (first_nav_s < 0 && to_avr.delivered_of(msg::MsgId::NavState) > 0) first_nav_s = now;
    if (first_nav_s < 0 || now < first_nav_s + kOperatorDelayS || !boundary) return;
    bool started;
    {
      std::lock_guard<std::mutex> lock(mu);
      started = snap.started;
    }
    if (started || (start_sent_s >= 0 && now < start_sent_s + kStartRetryS)) return;
    for (const msg::ParamSet& p : o.mission)
      send_operator(p);
    msg::MissionControl m;
    m.action = msg::MissionAction::Start;
    start_seq = operator_tx.next_seq();
    send_operator(m);
    start_sent_s = now;
  }

  void from_pty(bool noisy) {
    uint8_t buf[512];
    ssize_t n;
    while ((n = ::read(o.pty_master, buf, sizeof buf)) > 0) {
      to_avr.pass(buf, size_t(n));
      sim.uart_send(buf, size_t(n));
      boundary = buf[n - 1] == 0;
      if (noisy) {  // the kernel's console text lands between the proxy's writes
        const std::string line = console_noise_line(noise_rng);
        sim.uart_send(reinterpret_cast<const uint8_t*>(line.data()), line.size());
        std::lock_guard<std::mutex> lock(mu);
        snap.noise_bytes += line.size();
      }
    }
  }

  void to_pty() {
    uint8_t buf[512];
    while (!tx_pending.empty()) {
      size_t n = 0;
      while (n < sizeof buf && !tx_pending.empty()) {
        buf[n++] = tx_pending.front();
        tx_pending.pop_front();
      }
      to_proxy.pass(buf, n);
      const ssize_t w = ::write(o.pty_master, buf, n);
      if (w < ssize_t(n)) {  // the pty is full (nobody reads it): the bytes are lost, as on a wire
        break;
      }
    }
    tx_pending.clear();
  }

  bool step(double now, bool noisy) {
    const uint64_t target = uint64_t(now * sim.frequency());
    if (target > sim.cycle()) {
      const avrsim::RunState st = sim.run_cycles(target - sim.cycle());
      if (st == avrsim::RunState::Crashed || st == avrsim::RunState::Done) {
        std::lock_guard<std::mutex> lock(mu);
        snap.error = st == avrsim::RunState::Crashed ? "the leader firmware crashed under simavr"
                                                     : "the leader firmware stopped (sleep, cli)";
        return false;
      }
    }
    to_pty();
    from_pty(noisy);
    operate(now);
    const double lag_ms = (monotonic_s() - t0 - sim.time_s()) * 1000;
    std::lock_guard<std::mutex> lock(mu);
    snap.lag_max_ms = std::max(snap.lag_max_ms, lag_ms);
    snap.link.to_drone_side = to_avr.counters();
    snap.link.to_proxy = to_proxy.counters();
    snap.link.navstates = to_avr.delivered_of(msg::MsgId::NavState);
    snap.link.commands = to_proxy.delivered_of(msg::MsgId::Command);
    return true;
  }
};

AvrBridge::AvrBridge(AvrBridgeOptions o) : impl_(std::make_unique<Impl>(std::move(o))) {}

AvrBridge::~AvrBridge() {
  stop();
}

void AvrBridge::start() {
  impl_->t0 = monotonic_s();
  thread_ = std::thread([this] {
    while (!stop_) {
      if (!impl_->step(monotonic_s() - impl_->t0, noise_)) break;
      pollfd p{impl_->o.pty_master, POLLIN, 0};
      ::poll(&p, 1, 1);  // 1 ms pacing granularity: 11.5 byte times at 115200 baud
      std::lock_guard<std::mutex> lock(impl_->mu);
      impl_->snap.cpu_s = thread_cpu_s();
    }
  });
}

void AvrBridge::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

AvrSnapshot AvrBridge::snapshot() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->snap;
}

}  // namespace tandem::sitl
