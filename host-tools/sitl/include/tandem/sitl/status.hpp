// The live status line of a SITL run (pure): counters sampled by the supervisor once a
// second, turned into rates by differencing two samples.
#pragma once

#include <stdint.h>

#include <string>

namespace tandem::sitl {

// One direction of a serial line, counted where the supervisor relays it.
struct LineCounters {
  uint64_t frames_sent = 0;       // decoded before the line's bit errors
  uint64_t frames_delivered = 0;  // decoded after them: what the receiver acts on
  uint64_t frames_rejected = 0;   // failed CRC/COBS/schema after them
  uint64_t frames_forged = 0;     // accepted after them but not sent: must stay 0
  uint64_t bits_flipped = 0;
};

struct LinkCounters {
  LineCounters to_drone_side;  // NavState/Heartbeat... from the proxy: proxy -> controller
  LineCounters to_proxy;       // Command... from the controller (firmware or follower)
  uint64_t navstates = 0, commands = 0;
};

struct StatusSample {
  double t_s = 0;
  std::string leader_mission = "-";                      // the firmware's TrajectoryStatus state
  std::string leader_phase = "-", follower_phase = "-";  // the emulators' true phases
  std::string follower_state = "-";  // the follower program's supervisor state (its CSV)
  double follower_frame_hz = 0, follower_pose_hz = 0;  // its CSV, last 5 s it reached
  double follower_csv_s = 0;                           // the run time its CSV has reached
  uint64_t scene_frames = 0, scene_drops = 0;
  LinkCounters leader, follower;
  uint64_t navdata_dropped = 0;  // by the UDP relays
  int children_running = 0, children_total = 0;
};

// "t 12.0 s | leader Fly flying | follower Follow flying | pose 59.9/s of 60.0 | ..." with
// rates over [previous.t_s, now.t_s].
std::string status_line(const StatusSample& previous, const StatusSample& now);

}  // namespace tandem::sitl
