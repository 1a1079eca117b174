#include "tandem/sitl/status.hpp"

#include <cstdio>

namespace tandem::sitl {

namespace {

double rate(uint64_t a, uint64_t b, double dt) {
  return dt > 0 && b >= a ? double(b - a) / dt : 0;
}

std::string link(const char* name, const LinkCounters& a, const LinkCounters& b, double dt) {
  char buf[160];
  const uint64_t rejected = b.to_drone_side.frames_rejected + b.to_proxy.frames_rejected;
  std::snprintf(buf, sizeof buf, " | %s nav %.0f/s cmd %.0f/s rej %llu", name,
                rate(a.navstates, b.navstates, dt), rate(a.commands, b.commands, dt),
                static_cast<unsigned long long>(rejected));
  return buf;
}

}  // namespace

std::string status_line(const StatusSample& p, const StatusSample& n) {
  const double dt = n.t_s - p.t_s;
  char head[256];
  std::snprintf(head, sizeof head,
                "t %5.1f s | leader %s %s | follower %s %s | pose %.1f/s of %.1f (to %.0f s) | "
                "frames %.1f/s drop %llu",
                n.t_s, n.leader_mission.c_str(), n.leader_phase.c_str(), n.follower_state.c_str(),
                n.follower_phase.c_str(), n.follower_pose_hz, n.follower_frame_hz, n.follower_csv_s,
                rate(p.scene_frames, n.scene_frames, dt),
                static_cast<unsigned long long>(n.scene_drops));
  std::string s = head;
  s += link("L", p.leader, n.leader, dt);
  s += link("F", p.follower, n.follower, dt);
  if (n.navdata_dropped > 0)
    s += " | udp drop " + std::to_string(static_cast<unsigned long long>(n.navdata_dropped));
  s += " | procs " + std::to_string(n.children_running) + "/" + std::to_string(n.children_total);
  return s;
}

}  // namespace tandem::sitl
