// The processes of a SITL run and their command lines (pure): two AR.Drone emulators
// on distinct loopback addresses, a drone-proxy per drone (armel under qemu-arm, or
// native), the follower program (host build, or armhf under qemu-arm -cpu cortex-a8).
// The leader firmware (simavr), the scene renderer and the relays run as threads of the
// supervisor; they have no command line.
#pragma once

#include <stdint.h>

#include <string>
#include <vector>

#include "tandem/sim/scenario.hpp"
#include "tandem/sitl/faults.hpp"

namespace tandem::sitl {

struct Binaries {
  std::string tandem;           // this program (drone-sim)
  std::string proxy;            // drone-proxy (armel unless proxy_native)
  bool proxy_native = false;    // a host build of drone-proxy: no qemu
  std::string follower;         // follower (host build, or armhf with follower_armhf)
  bool follower_armhf = false;  // run it under qemu-arm -cpu cortex-a8
  std::string leader_elf;       // the leader firmware
  std::string qemu = "qemu-arm";
};

struct SitlOptions {
  std::string scenario = "line";
  double duration_s = 60;
  std::string out_dir;
  uint64_t seed = 1;
  Binaries bin;
  FaultOptions faults;
  bool full_frames = false;  // render every frame in full (default: around the markers)
  bool quiet = false;
};

// Where each drone's emulator listens (ports read back from its first stderr line) and
// where its proxy sends (the emulator itself, or a UDP relay in front of it).
struct DroneEndpoints {
  std::string emulator_address;            // 127.0.0.2 (leader), 127.0.0.3 (follower)
  std::string proxy_target;                // the address the proxy's --drone names
  uint16_t navdata_port = 0, at_port = 0;  // at proxy_target
  uint16_t truth_port = 0;                 // the scene's UDP port on 127.0.0.1
};

struct ProcessSpec {
  std::string name;  // leader-sim, follower-sim, leader-proxy, follower-proxy, follower
  std::vector<std::string> argv;
  std::string log;  // DIR/<name>.log
};

const char* emulator_address(Drone d);
std::string process_name(Drone d, const char* what);  // ("leader", "proxy") -> leader-proxy

// tandem drone-sim for drone d, with the scenario's gusts (gusts.*, seed, start yaw).
ProcessSpec emulator_spec(const SitlOptions& o, const sim::Scenario& s, Drone d,
                          uint16_t truth_port);
ProcessSpec proxy_spec(const SitlOptions& o, Drone d, const DroneEndpoints& e,
                       const std::string& pty_path);
ProcessSpec follower_spec(const SitlOptions& o, const std::string& camera_socket,
                          const std::string& pty_path);

// follower.yaml with the scenario's controller variant ("paper" / "improved") substituted.
std::string follower_yaml_with_variant(const std::string& yaml, const std::string& variant);

}  // namespace tandem::sitl
