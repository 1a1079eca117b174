// Strict follower.yaml loader: a table of every key (dotted path, with its unit as the
// name's suffix), each with its range and destination; the document is walked and every
// scalar must match one entry. A key that differs from a known one only in its unit
// suffix is reported as a bad unit.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "tandem/follower/follower_config.hpp"

namespace tandem::follower {

namespace {

using Setter = std::function<void(const YAML::Node&, const std::string& where)>;

struct Schema {
  std::map<std::string, Setter> keys;  // "control.roll.kp_frac_per_m" -> setter

  void number(const std::string& path, double* dst, double lo, double hi, double scale = 1) {
    keys[path] = [=](const YAML::Node& n, const std::string& where) {
      double v = 0;
      if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
        throw std::invalid_argument(where + ": expected a number");
      }
      if (v < lo || v > hi) {
        std::ostringstream m;
        m << where << " = " << v << " is out of range [" << lo << ", " << hi << "]";
        throw std::invalid_argument(m.str());
      }
      *dst = v * scale;
    };
  }
  void boolean(const std::string& path, bool* dst) {
    keys[path] = [=](const YAML::Node& n, const std::string& where) {
      if (!n.IsScalar() || !YAML::convert<bool>::decode(n, *dst)) {
        throw std::invalid_argument(where + ": expected true or false");
      }
    };
  }
  template <class E>
  void choice(const std::string& path, E* dst, std::vector<std::pair<std::string, E>> values) {
    keys[path] = [=](const YAML::Node& n, const std::string& where) {
      std::string names;
      for (const auto& [name, value] : values) {
        if (n.IsScalar() && n.Scalar() == name) {
          *dst = value;
          return;
        }
        names += (names.empty() ? "" : " or ") + name;
      }
      throw std::invalid_argument(where + ": expected " + names);
    };
  }
  void gains(const std::string& path, PidGains* g, const std::string& unit, double kp_max,
             double ki_max, double kd_max, bool with_integral) {
    number(path + ".kp_frac_per_" + unit, &g->kp, 0, kp_max);
    number(path + ".kd_frac_s_per_" + unit, &g->kd, 0, kd_max);
    if (with_integral) {
      number(path + ".ki_frac_per_" + unit + "_s", &g->ki, 0, ki_max);
      number(path + ".integral_limit_frac", &g->integral_limit, 0, 1);
    }
    number(path + ".output_limit_frac", &g->output_limit, 0.01, 1);
  }
};

Schema make_schema(FollowerConfig* c) {
  Schema s;
  PipelineConfig& p = c->pipeline;
  s.boolean("pipeline.track", &p.track);
  s.boolean("pipeline.use_history", &p.use_history);
  s.boolean("pipeline.use_imu_gravity", &p.use_imu_gravity);
  s.number("pipeline.max_history_ms", &p.max_history_ms, 1, 1000);
  s.number("pipeline.max_imu_age_ms", &p.max_imu_age_ms, 1, 1000);
  s.choice<CentreKind>("pipeline.centre", &p.centre,
                       {{"subpixel", CentreKind::Subpixel}, {"bbox", CentreKind::BoundingBox}});
  s.choice<pose::P3PSolver>("pipeline.solver", &p.pose.solver,
                            {{"inscribed-angle", pose::P3PSolver::InscribedAngle},
                             {"lambda-twist", pose::P3PSolver::LambdaTwist},
                             {"ding", pose::P3PSolver::Ding}});
  FilterConfig& f = c->filter;
  s.choice<FilterKind>("filter.kind", &f.kind,
                       {{"low-pass", FilterKind::LowPass}, {"alpha-beta", FilterKind::AlphaBeta}});
  // Cut-offs below the 30 Hz Nyquist frequency of 60 fps.
  s.number("filter.position_cutoff_hz", &f.position_cutoff_hz, 0.05, 30);
  s.number("filter.velocity_cutoff_hz", &f.velocity_cutoff_hz, 0.05, 30);
  s.number("filter.yaw_cutoff_hz", &f.yaw_cutoff_hz, 0.05, 30);
  s.number("filter.reset_after_ms", &f.reset_after_ms, 10, 10000);
  ControllerConfig& k = c->controller;
  s.choice<ControllerVariant>(
      "control.variant", &k.variant,
      {{"paper", ControllerVariant::Paper}, {"improved", ControllerVariant::Improved}});
  s.number("control.setpoint.x_m", &k.setpoint_m.x(), 0.5, 4.0);
  s.number("control.setpoint.y_m", &k.setpoint_m.y(), -2.0, 2.0);
  s.number("control.setpoint.z_m", &k.setpoint_m.z(), -2.0, 2.0);
  s.gains("control.roll", &k.lateral, "m", 5, 5, 5, true);
  s.gains("control.pitch", &k.longitudinal, "m", 5, 5, 5, true);
  s.gains("control.height", &k.height, "m", 10, 10, 10, true);
  s.gains("control.yaw", &k.yaw, "rad", 10, 0, 5, false);
  s.number("control.latency_ms", &k.latency_ms, 0, 500);
  s.number("control.max_prediction_ms", &k.max_prediction_ms, 0, 500);
  s.number("control.feed_forward_frac", &k.feed_forward_gain, 0, 1);
  s.number("control.drone.euler_angle_max_deg", &k.euler_angle_max_rad, 1, 30, M_PI / 180);
  s.number("control.drone.drag_per_s", &k.drag_per_s, 0.01, 5);
  SupervisorConfig& v = c->supervisor;
  s.number("supervisor.lost_hover_ms", &v.lost_hover_ms, 1, 1000);
  s.number("supervisor.lost_land_ms", &v.lost_land_ms, 100, 60000);
  s.number("supervisor.max_pose_age_ms", &v.max_pose_age_ms, 1, 1000);
  s.number("supervisor.takeoff_timeout_ms", &v.takeoff_timeout_ms, 1000, 60000);
  s.number("supervisor.acquire_timeout_ms", &v.acquire_timeout_ms, 100, 600000);
  s.number("supervisor.navstate_timeout_ms", &v.navstate_timeout_ms, 50, 10000);
  s.number("supervisor.navstate_land_ms", &v.navstate_land_ms, 50, 10000);
  s.boolean("supervisor.land_on_low_battery", &v.land_on_low_battery);
  return s;
}

// The unit suffixes of the keys (longest first), so a key can be split into name and unit.
constexpr const char* kUnits[] = {
    "_frac_s_per_rad", "_frac_s_per_m", "_frac_per_rad", "_frac_per_m_s", "_frac_per_m", "_per_s",
    "_frac",           "_deg",          "_hz",           "_ms",           "_m"};

std::string stem_of(const std::string& key) {
  for (const char* u : kUnits) {
    const std::string unit(u);
    if (key.size() > unit.size() && key.compare(key.size() - unit.size(), unit.size(), unit) == 0) {
      return key.substr(0, key.size() - unit.size());
    }
  }
  return key;
}

// "filter.position_cutoff_khz" or "filter.position_cutoff" against
// "filter.position_cutoff_hz": the same key with another (or no) unit.
std::string known_with_other_unit(const Schema& s, const std::string& path) {
  for (const auto& entry : s.keys) {
    const std::string stem = stem_of(entry.first);
    if (stem == entry.first) continue;  // a key without a unit (true/false, a choice)
    const bool same_name =
        path == stem ||
        (path.size() > stem.size() && path.compare(0, stem.size(), stem) == 0 &&
         path[stem.size()] == '_' && path.find('.', stem.size()) == std::string::npos);
    if (same_name) return entry.first;
  }
  return "";
}

// "control.roll" is a section: some key starts with "control.roll.".
bool is_section(const Schema& s, const std::string& path) {
  const auto it = s.keys.lower_bound(path + ".");
  return it != s.keys.end() && it->first.compare(0, path.size() + 1, path + ".") == 0;
}

// Bounds on the walk: an alias can make the node graph cyclic (`a: &x {b: *x}`) or
// exponential (maps of aliases of maps), and the deepest key has four levels.
constexpr int kMaxDepth = 16;
constexpr int kMaxNodes = 10000;

struct WalkBudget {
  int nodes_left = kMaxNodes;
};

void walk(const YAML::Node& node, const std::string& prefix, const Schema& s,
          const std::string& source, int depth, WalkBudget* budget) {
  const std::string where = source + ": " + (prefix.empty() ? "top level" : prefix);
  if (depth > kMaxDepth)
    throw std::invalid_argument(where + ": nested deeper than " + std::to_string(kMaxDepth));
  for (const auto& kv : node) {
    if (--budget->nodes_left < 0)
      throw std::invalid_argument(source + ": more than " + std::to_string(kMaxNodes) +
                                  " keys (aliases?)");
    if (!kv.first.IsScalar()) throw std::invalid_argument(where + ": a key must be a plain name");
    const std::string key = kv.first.Scalar();
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    const auto it = s.keys.find(path);
    if (it != s.keys.end()) {
      it->second(kv.second, source + ": " + path);
    } else if (kv.second.IsMap()) {
      walk(kv.second, path, s, source, depth + 1, budget);
    } else if (is_section(s, path)) {
      // An empty section keeps its defaults; anything else in its place is an error.
      if (!kv.second.IsNull())
        throw std::invalid_argument(source + ": " + path + ": expected a mapping");
    } else {
      const std::string other = known_with_other_unit(s, path);
      if (!other.empty()) {
        throw std::invalid_argument(source + ": " + path + ": wrong unit, expected " + other);
      }
      throw std::invalid_argument(source + ": " + path +
                                  ": unknown key (docs/follower.md lists the keys)");
    }
  }
}

void check_consistency(const FollowerConfig& c, const std::string& source) {
  if (c.supervisor.lost_land_ms <= c.supervisor.lost_hover_ms) {
    throw std::invalid_argument(source +
                                ": supervisor.lost_land_ms must be longer than lost_hover_ms");
  }
}

}  // namespace

void apply_follower_yaml(const std::string& yaml_text, const std::string& source,
                         FollowerConfig* base) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": malformed YAML at line " +
                                std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (root.IsNull()) return;  // empty document: all defaults
  if (!root.IsMap()) throw std::invalid_argument(source + ": expected a mapping of sections");
  FollowerConfig c = *base;  // all or nothing
  const Schema s = make_schema(&c);
  WalkBudget budget;
  walk(root, "", s, source, 0, &budget);
  check_consistency(c, source);
  *base = c;
}

FollowerConfig parse_follower_yaml(const std::string& yaml_text, const std::string& source) {
  FollowerConfig c;
  apply_follower_yaml(yaml_text, source, &c);
  return c;
}

}  // namespace tandem::follower
