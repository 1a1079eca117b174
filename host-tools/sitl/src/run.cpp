#include <poll.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "supervisor_parts.hpp"
#include "tandem/sim/vehicles.hpp"

namespace tandem::sitl::detail {

namespace {

std::string camera_socket(const SitlOptions& o) {
  const std::string p = o.out_dir + "/camera.sock";
  return p.size() < 100 ? p : "/tmp/tandem-sitl-" + std::to_string(::getpid()) + ".sock";
}

std::string fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

Run::Run(const SitlOptions& o, const sim::Scenario& s, const follower::FollowerConfig& fc)
    : o_(o),
      s_(s),
      fc_(fc),
      events_(schedule(o.faults, o.duration_s)),
      to_follower_(o.faults.serial_ber, o.seed * 7 + 1),
      to_proxy_(o.faults.serial_ber, o.seed * 7 + 2) {
  faults_csv_.open(o.out_dir + "/faults.csv");
  faults_csv_ << "t_s,fault,observed\n";
}

Run::~Run() {
  stop_all();
}

void Run::log_fault(double t, const std::string& fault, const std::string& detail) {
  observations_.push_back({t, fault, detail});
  faults_csv_ << fixed(t, 3) << ',' << fault << ',' << detail << '\n' << std::flush;
  if (!o_.quiet)
    std::cerr << "\ntandem sitl: [" << fixed(t, 1) << "] " << fault << ": " << detail << std::endl;
}

void Run::start_emulator(Drone d) {
  const int i = index(d);
  truth_fd_[i] = bound_udp(&truth_port_[i]);
  sim_[i] = std::make_unique<Child>(emulator_spec(o_, s_, d, truth_port_[i]));
  sim_[i]->start();
  ep_[i].emulator_address = emulator_address(d);
  wait_for_ports(*sim_[i], &ep_[i]);
  ep_[i].proxy_target = ep_[i].emulator_address;
  start_relays(d);
}

// With navdata loss or reordering, the proxy talks to a relay in front of the emulator.
void Run::start_relays(Drone d) {
  const FaultOptions& f = o_.faults;
  if (f.navdata_loss <= 0 && f.navdata_reorder <= 0) return;
  const int i = index(d);
  const std::string addr = d == Drone::Leader ? "127.0.0.4" : "127.0.0.5";
  nav_relay_[i] = std::make_unique<UdpRelay>(
      addr, ep_[i].emulator_address, ep_[i].navdata_port,
      std::make_unique<PacketImpairment>(f.navdata_loss, f.navdata_reorder, o_.seed * 11 + i));
  at_relay_[i] = std::make_unique<UdpRelay>(addr, ep_[i].emulator_address, ep_[i].at_port, nullptr);
  ep_[i].proxy_target = addr;
  ep_[i].navdata_port = nav_relay_[i]->port();
  ep_[i].at_port = at_relay_[i]->port();
}

void Run::start_all() {
  start_emulator(Drone::Leader);
  start_emulator(Drone::Follower);
  proxy_[0] = std::make_unique<Child>(proxy_spec(o_, Drone::Leader, ep_[0], leader_pty_.path));
  proxy_[1] = std::make_unique<Child>(proxy_spec(o_, Drone::Follower, ep_[1], proxy_pty_.path));
  const std::string socket = camera_socket(o_);
  follower_ = std::make_unique<Child>(follower_spec(o_, socket, follower_pty_.path), true);
  for (auto* c : {proxy_[0].get(), proxy_[1].get(), follower_.get()})
    c->start();
  AvrBridgeOptions a;
  a.elf = o_.bin.leader_elf;
  a.pty_master = leader_pty_.master;
  a.mission = sim::detail::leader_mission_params(s_);
  a.ber = o_.faults.serial_ber;
  a.seed = o_.seed;
  avr_ = std::make_unique<AvrBridge>(a);
  t0_ = monotonic_s();
  avr_->start();
  SceneOptions so;
  so.scenario = s_;
  so.pipeline = fc_.pipeline;
  so.setpoint_m = fc_.controller.setpoint_m;
  so.leader_truth_fd = truth_fd_[0];
  so.follower_truth_fd = truth_fd_[1];
  truth_fd_[0] = truth_fd_[1] = -1;  // the scene owns them now
  so.socket_path = socket;
  so.faults = o_.faults;
  so.full_frames = o_.full_frames;
  so.t0_s = t0_;
  AvrBridge* avr = avr_.get();
  so.leader_flying_figure = [avr] { return avr->snapshot().flying_figure; };
  scene_ = std::make_unique<Scene>(so);
  scene_->start();
  tail_ = std::make_unique<FollowerTail>(o_.out_dir + "/follower.csv", t0_);
  end_t_ = o_.duration_s;
}

void Run::pump_follower_line() {
  uint8_t buf[1024];
  ssize_t n;
  while ((n = ::read(proxy_pty_.master, buf, sizeof buf)) > 0) {
    to_follower_.pass(buf, size_t(n));
    (void)!::write(follower_pty_.master, buf, size_t(n));  // a full pty drops, as a wire would
  }
  while ((n = ::read(follower_pty_.master, buf, sizeof buf)) > 0) {
    to_proxy_.pass(buf, size_t(n));
    (void)!::write(proxy_pty_.master, buf, size_t(n));
  }
}

LinkCounters Run::follower_link() const {
  LinkCounters l;
  l.to_drone_side = to_follower_.counters();
  l.to_proxy = to_proxy_.counters();
  l.navstates = to_follower_.delivered_of(msg::MsgId::NavState);
  l.commands = to_proxy_.delivered_of(msg::MsgId::Command);
  return l;
}

}  // namespace tandem::sitl::detail
