#include "tandem/sitl/supervisor.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "supervisor_parts.hpp"

namespace tandem::sitl {

namespace {
std::atomic<bool> g_stop{false};
}  // namespace

void request_stop() {
  g_stop = true;
}

namespace detail {

int bound_udp(uint16_t* port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (fd < 0 || ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
    throw SitlError(std::string("truth socket: ") + std::strerror(errno));
  *port = ntohs(a.sin_port);
  return fd;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The emulator's first stderr line names its ports: "... listening A navdata N at M ...".
void wait_for_ports(Child& c, DroneEndpoints* e) {
  const double end = monotonic_s() + 20;
  while (monotonic_s() < end) {
    std::istringstream in(read_file(c.spec().log));
    std::string line;
    while (std::getline(in, line)) {
      if (line.find("listening") == std::string::npos || !in.good()) continue;
      std::istringstream w(line);
      std::string word;
      int nav = 0, at = 0;
      while (w >> word) {
        if (word == "navdata") w >> nav;
        if (word == "at") w >> at;
      }
      e->navdata_port = uint16_t(nav);
      e->at_port = uint16_t(at);
      return;
    }
    if (!c.running())
      throw SitlError(c.name() + " exited (" + c.last_exit() + "): see " + c.spec().log);
    ::usleep(10000);
  }
  throw SitlError(c.name() + " did not report its ports within 20 s: see " + c.spec().log);
}

void FollowerTail::poll() {
  std::ifstream in(path_, std::ios::binary);
  if (!in) return;
  in.seekg(std::streamoff(offset_));
  std::string chunk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t start = 0, nl;
  while ((nl = chunk.find('\n', start)) != std::string::npos) {
    line(chunk.substr(start, nl - start));
    start = nl + 1;
  }
  offset_ += start;
}

void FollowerTail::line(const std::string& l) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(l);
  while (std::getline(in, cell, ','))
    cells.push_back(cell);
  if (!header_done_) {
    for (size_t i = 0; i < cells.size(); ++i) {
      if (cells[i] == "time_s") c_time_ = i;
      if (cells[i] == "pose_valid") c_pose_ = i;
      if (cells[i] == "state") c_state_ = i;
    }
    header_done_ = true;
    return;
  }
  if (cells.size() <= std::max({c_time_, c_pose_, c_state_})) return;
  ++rows;
  const double t = std::stod(cells[c_time_]) - t0_s_;
  if (cells[c_pose_] == "1") {
    ++poses;
    last_pose_s = t;
    pose_times_.push_back(t);
  }
  recent_.emplace_back(t, cells[c_pose_] == "1");
  while (!recent_.empty() && recent_.front().first < t - 5)
    recent_.pop_front();
  if (cells[c_state_] != state) {
    state = cells[c_state_];
    transitions.push_back({t, state});
  }
}

double FollowerTail::first_pose_after(double t) const {
  const auto it = std::upper_bound(pose_times_.begin(), pose_times_.end(), t);
  return it == pose_times_.end() ? -1 : *it;
}

double FollowerTail::frame_rate_hz() const {
  return double(recent_.size()) / 5.0;
}

double FollowerTail::pose_rate_hz() const {
  size_t n = 0;
  for (const auto& r : recent_)
    n += r.second ? 1 : 0;
  return double(n) / 5.0;
}

}  // namespace detail

int run_sitl(const SitlOptions& o, const sim::Scenario& s, const follower::FollowerConfig& fc,
             const std::string& follower_yaml) {
  g_stop = false;
  std::filesystem::create_directories(o.out_dir);
  for (const auto& f : std::filesystem::directory_iterator(o.out_dir)) {  // an earlier run's
    const std::string ext = f.path().extension().string();
    if (ext == ".log" || ext == ".csv" || f.path().filename() == "pids.txt")
      std::filesystem::remove(f.path());
  }
  {
    std::ofstream y(o.out_dir + "/follower.yaml");
    y << follower_yaml;
    if (!y) throw SitlError("cannot write " + o.out_dir + "/follower.yaml");
  }
  detail::Run run(o, s, fc);
  run.start_all();
  const int code = run.loop(g_stop);
  run.stop_all();
  run.report();
  return code;
}

}  // namespace tandem::sitl
