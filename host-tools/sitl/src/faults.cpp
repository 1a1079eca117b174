#include "tandem/sitl/faults.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace tandem::sitl {

namespace {

double number(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v) || v < 0)
    throw FaultError(what + ": '" + s + "' is not a number of seconds >= 0");
  return v;
}

}  // namespace

const char* to_string(Drone d) {
  return d == Drone::Leader ? "leader" : "follower";
}

const char* to_string(FaultAction a) {
  switch (a) {
    case FaultAction::KillProxy:
      return "kill-proxy";
    case FaultAction::RestartProxy:
      return "restart-proxy";
    case FaultAction::KillFollower:
      return "kill-follower";
    case FaultAction::NoiseStart:
      return "console-noise-start";
    case FaultAction::NoiseStop:
      return "console-noise-stop";
    case FaultAction::OcclusionStart:
      return "occlusion-start";
    case FaultAction::OcclusionStop:
      return "occlusion-stop";
  }
  return "?";
}

bool FaultOptions::any() const {
  return !proxy_kills.empty() || !follower_kills_s.empty() || serial_ber > 0 ||
         !console_noise.empty() || navdata_loss > 0 || navdata_reorder > 0 || !occlusions.empty();
}

Window parse_window(const std::string& text, const std::string& what, double default_for_s) {
  const size_t plus = text.find('+');
  Window w;
  w.at_s = number(text.substr(0, plus), what);
  w.for_s = plus == std::string::npos ? default_for_s : number(text.substr(plus + 1), what);
  return w;
}

ProxyKill parse_proxy_kill(const std::string& text) {
  const std::string what = "--kill-proxy " + text;
  const size_t at = text.find('@');
  const std::string who = text.substr(0, at);
  ProxyKill k;
  if (who == "leader") {
    k.drone = Drone::Leader;
  } else if (who == "follower") {
    k.drone = Drone::Follower;
  } else {
    throw FaultError(what + ": expected leader@T[+D] or follower@T[+D]");
  }
  if (at == std::string::npos) throw FaultError(what + ": expected " + who + "@T[+D]");
  k.window = parse_window(text.substr(at + 1), what, 3.0);
  return k;
}

double parse_rate(const std::string& text, const std::string& what) {
  std::string s = text;
  double scale = 1;
  if (!s.empty() && s.back() == '%') {
    s.pop_back();
    scale = 0.01;
  }
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end) * scale;
  if (s.empty() || *end != '\0' || !(v >= 0 && v < 1))
    throw FaultError(what + " '" + text + "': expected a probability in [0, 1) (0.01, 1e-3, 10%)");
  return v;
}

std::vector<FaultEvent> schedule(const FaultOptions& f, double duration_s) {
  std::vector<FaultEvent> ev;
  auto add = [&](double t, FaultAction a, Drone d, const std::string& flag) {
    if (t > duration_s)
      throw FaultError(flag + ": at " + std::to_string(t) + " s, after the run's end (--duration)");
    ev.push_back({t, a, d});
  };
  for (size_t i = 0; i < f.proxy_kills.size(); ++i) {
    const ProxyKill& k = f.proxy_kills[i];
    for (size_t j = 0; j < i; ++j) {
      const ProxyKill& o = f.proxy_kills[j];
      if (o.drone == k.drone && k.window.at_s <= o.window.end_s() &&
          o.window.at_s <= k.window.end_s())
        throw FaultError(std::string("--kill-proxy: two kills of the ") + to_string(k.drone) +
                         " proxy overlap");
    }
    add(k.window.at_s, FaultAction::KillProxy, k.drone, "--kill-proxy");
    add(k.window.end_s(), FaultAction::RestartProxy, k.drone, "--kill-proxy");
  }
  for (double t : f.follower_kills_s)
    add(t, FaultAction::KillFollower, Drone::Follower, "--kill-follower");
  for (const Window& w : f.console_noise) {
    add(w.at_s, FaultAction::NoiseStart, Drone::Leader, "--console-noise");
    add(w.end_s(), FaultAction::NoiseStop, Drone::Leader, "--console-noise");
  }
  for (const Window& w : f.occlusions) {
    add(w.at_s, FaultAction::OcclusionStart, Drone::Follower, "--occlude");
    add(w.end_s(), FaultAction::OcclusionStop, Drone::Follower, "--occlude");
  }
  std::stable_sort(ev.begin(), ev.end(),
                   [](const FaultEvent& a, const FaultEvent& b) { return a.t_s < b.t_s; });
  return ev;
}

namespace {
bool inside(const std::vector<Window>& ws, double t) {
  return std::any_of(ws.begin(), ws.end(),
                     [&](const Window& w) { return t >= w.at_s && t < w.end_s(); });
}
}  // namespace

bool occluded(const FaultOptions& f, double t_s) {
  return inside(f.occlusions, t_s);
}

bool console_noisy(const FaultOptions& f, double t_s) {
  return inside(f.console_noise, t_s);
}

}  // namespace tandem::sitl
