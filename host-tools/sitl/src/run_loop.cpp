#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "supervisor_parts.hpp"

namespace tandem::sitl::detail {

namespace {

std::string secs(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f s", v);
  return b;
}

}  // namespace

void Run::apply(const FaultEvent& e) {
  const int i = index(e.drone);
  const double t = e.t_s;
  switch (e.action) {
    case FaultAction::KillProxy:
      proxy_[i]->signal(SIGKILL);
      proxy_down_[i] = true;
      log_fault(t, "kill " + proxy_[i]->name(), "SIGKILL");
      break;
    case FaultAction::RestartProxy:
      while (proxy_[i]->running())
        ::usleep(1000);
      proxy_[i]->start();
      proxy_down_[i] = false;
      restart_t_[i] = t;
      restart_navs_[i] = i == 0 ? avr_->snapshot().link.navstates : follower_link().navstates;
      log_fault(t, "restart " + proxy_[i]->name(),
                "drone " +
                    (i == 0 ? scene_->snapshot().leader_phase : scene_->snapshot().follower_phase) +
                    " while the proxy was down");
      break;
    case FaultAction::KillFollower:
      follower_->signal(SIGKILL);
      follower_killed_ = true;
      follower_kill_t_ = t;
      log_fault(t, "kill follower", "SIGKILL; its drone " + scene_->snapshot().follower_phase);
      break;
    case FaultAction::NoiseStart:
    case FaultAction::NoiseStop:
      avr_->set_console_noise(e.action == FaultAction::NoiseStart);
      log_fault(t, to_string(e.action), "leader line");
      break;
    case FaultAction::OcclusionStart:
      log_fault(t, "occlusion start", "follower " + tail_->state);
      break;
    case FaultAction::OcclusionStop:
      occlusion_end_t_ = t;
      log_fault(t, "occlusion end", "follower " + tail_->state);
      break;
  }
}

// What happens after a fault: the time to recover, measured here.
void Run::watch(double t) {
  for (int i = 0; i < 2; ++i) {
    if (restart_t_[i] < 0) continue;
    const uint64_t navs = i == 0 ? avr_->snapshot().link.navstates : follower_link().navstates;
    if (navs > restart_navs_[i]) {
      log_fault(t, proxy_[i]->name() + " resumed",
                "NavState again " + secs(t - restart_t_[i]) + " after the restart");
      restart_t_[i] = -1;
    }
  }
  if (follower_kill_t_ >= 0 && scene_->snapshot().follower_phase == "landed") {
    log_fault(t, "follower's drone landed", secs(t - follower_kill_t_) + " after the kill");
    follower_kill_t_ = -1;
  }
  const double pose_s = occlusion_end_t_ >= 0 ? tail_->first_pose_after(occlusion_end_t_) : -1;
  if (pose_s >= 0) {  // the capture time of the first pose after it (the CSV lags)
    log_fault(pose_s, "pose reacquired",
              secs(pose_s - occlusion_end_t_) + " after the occlusion; follower " + tail_->state);
    occlusion_end_t_ = -1;
  }
}

// False (and failure_ set) when a child died that no fault killed.
bool Run::check_children(double t) {
  for (auto* c :
       {sim_[0].get(), sim_[1].get(), proxy_[0].get(), proxy_[1].get(), follower_.get()}) {
    if (c->running()) continue;
    if ((c == proxy_[0].get() && proxy_down_[0]) || (c == proxy_[1].get() && proxy_down_[1]))
      continue;
    if (c == follower_.get() && follower_killed_) continue;
    failure_ =
        c->name() + " exited (" + c->last_exit() + ") at " + secs(t) + ": see " + c->spec().log;
    return false;
  }
  const std::string avr_error = avr_->snapshot().error;
  if (!avr_error.empty()) failure_ = avr_error;
  return avr_error.empty();
}

StatusSample Run::sample(double t) {
  StatusSample s;
  s.t_s = t;
  const AvrSnapshot a = avr_->snapshot();
  const SceneSnapshot sc = scene_->snapshot();
  s.leader_mission = a.mission_state;
  s.leader_phase = sc.leader_phase;
  s.follower_phase = sc.follower_phase;
  s.follower_state = tail_->state;
  s.follower_frame_hz = tail_->frame_rate_hz();
  s.follower_pose_hz = tail_->pose_rate_hz();
  s.follower_csv_s = tail_->latest_s();
  s.scene_frames = sc.frames;
  s.scene_drops = sc.drops;
  s.leader = a.link;
  s.follower = follower_link();
  for (int i = 0; i < 2; ++i)
    if (nav_relay_[i]) s.navdata_dropped += nav_relay_[i]->impairment()->dropped();
  for (auto* c :
       {sim_[0].get(), sim_[1].get(), proxy_[0].get(), proxy_[1].get(), follower_.get()}) {
    ++s.children_total;
    s.children_running += c->running() ? 1 : 0;
  }
  return s;
}

// The lines and relays keep running while the follower lands on SIGTERM (about 3 s), so its
// Land reaches the drone; SIGKILL after `grace_s`.
void Run::land_follower(double grace_s) {
  follower_->signal(SIGTERM);
  const double end = monotonic_s() + grace_s;
  while (follower_->running() && monotonic_s() < end)
    pump(2);
  follower_->stop(0);
}

void Run::pump(int timeout_ms) {
  std::vector<pollfd> fds = {{proxy_pty_.master, POLLIN, 0}, {follower_pty_.master, POLLIN, 0}};
  for (int i = 0; i < 2; ++i) {
    if (!nav_relay_[i]) continue;
    for (UdpRelay* r : {nav_relay_[i].get(), at_relay_[i].get()}) {
      fds.push_back({r->proxy_fd(), POLLIN, 0});
      fds.push_back({r->emulator_fd(), POLLIN, 0});
    }
  }
  ::poll(fds.data(), fds.size(), timeout_ms);
  pump_follower_line();
  for (int i = 0; i < 2; ++i) {
    if (!nav_relay_[i]) continue;
    for (UdpRelay* r : {nav_relay_[i].get(), at_relay_[i].get()}) {
      r->from_proxy();
      r->from_emulator();
    }
  }
}

int Run::loop(const std::atomic<bool>& stop) {
  const bool tty = !o_.quiet && ::isatty(2);
  const double start_s = s_.follower_start_s;
  while (!stop) {
    const double t = monotonic_s() - t0_;
    loop_end_s_ = t;
    if (t >= end_t_) break;
    pump(2);
    if (!started_follower_ && t >= start_s) {
      started_follower_ = follower_->say("start\n");
      if (!o_.quiet)
        std::cerr << (tty ? "\n" : "") << "tandem sitl: [" << t << "] follower: start\n";
    }
    while (next_event_ < events_.size() && events_[next_event_].t_s <= t)
      apply(events_[next_event_++]);
    if (!check_children(t)) return 1;
    if (t >= next_watch_) {  // fault outcomes to 50 ms
      watch(t);
      next_watch_ = t + 0.05;
    }
    if (t >= next_status_) {
      tail_->poll();
      // Once a second on a terminal, else every 5 s; rates over the printed interval.
      if (!o_.quiet && (tty || int(t) % 5 == 0)) {
        const StatusSample now = sample(t);
        std::cerr << (tty ? "\r" : "") << status_line(last_, now) << (tty ? "\x1b[K" : "\n")
                  << std::flush;
        last_ = now;
      }
      next_status_ += 1;
    }
  }
  if (tty) std::cerr << "\n";
  return 0;
}

void Run::stop_all() {
  if (follower_) land_follower(8.0);
  if (scene_) scene_->stop();
  for (auto& p : proxy_)
    if (p) p->stop(2.0);
  if (avr_) avr_->stop();
  for (auto& e : sim_)
    if (e) e->stop(2.0);
  if (!failure_.empty()) {
    std::cerr << "tandem sitl: " << failure_ << "; stopped every process\n";
    failure_reported_ = failure_;
    failure_.clear();
  }
}

}  // namespace tandem::sitl::detail
