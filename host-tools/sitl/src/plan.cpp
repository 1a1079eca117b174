#include "tandem/sitl/plan.hpp"

#include <regex>
#include <sstream>

namespace tandem::sitl {

namespace {
std::string number(double v) {  // 6 significant digits, as the scenario YAML would write it
  std::ostringstream o;
  o << v;
  return o.str();
}
}  // namespace

const char* emulator_address(Drone d) {
  return d == Drone::Leader ? "127.0.0.2" : "127.0.0.3";
}

std::string process_name(Drone d, const char* what) {
  return std::string(to_string(d)) + "-" + what;
}

ProcessSpec emulator_spec(const SitlOptions& o, const sim::Scenario& s, Drone d,
                          uint16_t truth_port) {
  ProcessSpec p;
  p.name = process_name(d, "sim");
  p.log = o.out_dir + "/" + p.name + ".log";
  // The leader is an AR.Drone 1.0, the follower a 2.0; distinct seeds as in tandem sim.
  const uint64_t seed = d == Drone::Leader ? o.seed : o.seed + 1000;
  p.argv = {o.bin.tandem,      "drone-sim",
            "--address",       emulator_address(d),
            "--navdata-port",  "0",
            "--at-port",       "0",
            "--seed",          std::to_string(seed),
            "--drone-version", d == Drone::Leader ? "1" : "2",
            "--log",           o.out_dir + "/" + to_string(d) + "-truth.csv",
            "--truth-udp",     "127.0.0.1:" + std::to_string(truth_port)};
  // tandem sim's wind: one Gauss-Markov stream of the scenario's seed over both drones; the
  // follower's model frame is turned by its start yaw (the leader starts at yaw 0).
  for (const std::string& a :
       {std::string("--gusts"), number(s.gust_sd_m_s), std::string("--gusts-tau"),
        number(s.gust_tau_s), std::string("--gusts-seed"), std::to_string(s.seed),
        std::string("--gusts-yaw-deg"), number(d == Drone::Leader ? 0.0 : s.start_yaw_deg)})
    p.argv.push_back(a);
  return p;
}

ProcessSpec proxy_spec(const SitlOptions& o, Drone d, const DroneEndpoints& e,
                       const std::string& pty_path) {
  ProcessSpec p;
  p.name = process_name(d, "proxy");
  p.log = o.out_dir + "/" + p.name + ".log";
  if (!o.bin.proxy_native) p.argv = {o.bin.qemu, "-cpu", "arm926"};
  for (const std::string& a :
       {o.bin.proxy, std::string("--serial"), pty_path, std::string("--drone"), e.proxy_target,
        std::string("--navdata-port"), std::to_string(e.navdata_port), std::string("--at-port"),
        std::to_string(e.at_port), std::string("--verbose")})
    p.argv.push_back(a);
  return p;
}

ProcessSpec follower_spec(const SitlOptions& o, const std::string& camera_socket,
                          const std::string& pty_path) {
  ProcessSpec p;
  p.name = "follower";
  p.log = o.out_dir + "/follower.log";
  if (o.bin.follower_armhf) p.argv = {o.bin.qemu, "-cpu", "cortex-a8"};
  for (const std::string& a :
       {o.bin.follower, std::string("--camera"), "sim:" + camera_socket, std::string("--serial"),
        pty_path, std::string("--config"), o.out_dir + "/follower.yaml", std::string("--log"),
        o.out_dir + "/follower.csv", std::string("--verbose")})
    p.argv.push_back(a);
  return p;
}

std::string follower_yaml_with_variant(const std::string& yaml, const std::string& variant) {
  static const std::regex kVariant(R"((\n\s*variant:\s*)[A-Za-z]+)");
  if (!std::regex_search(yaml, kVariant))
    throw std::invalid_argument("follower.yaml has no 'variant:' key to set to " + variant);
  return std::regex_replace(yaml, kVariant, "$1" + variant,
                            std::regex_constants::format_first_only);
}

}  // namespace tandem::sitl
