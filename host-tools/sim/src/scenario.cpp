#include "tandem/sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

namespace tandem::sim {

namespace {

struct Key {
  const char* name;
  const char* doc;  // unit and meaning
  std::function<void(Scenario&, const std::string& key, const std::string& value)> set;
};

double number(const std::string& key, const std::string& v, double lo, double hi) {
  size_t used = 0;
  double d = 0;
  try {
    d = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size() || !std::isfinite(d)) {
    throw ScenarioError("key '" + key +
                        "': expected a plain number (the unit is in the key name), got '" + v +
                        "'");
  }
  if (d < lo || d > hi) {
    std::ostringstream m;
    m << "key '" << key << "': " << v << " is outside [" << lo << ", " << hi << "]";
    throw ScenarioError(m.str());
  }
  return d;
}

bool boolean(const std::string& key, const std::string& v) {
  if (v == "true") return true;
  if (v == "false") return false;
  throw ScenarioError("key '" + key + "': expected true or false, got '" + v + "'");
}

Key num(const char* name, const char* doc, double Scenario::*field, double lo, double hi) {
  return {name, doc, [=](Scenario& s, const std::string& k, const std::string& v) {
            s.*field = number(k, v, lo, hi);
          }};
}
Key flag(const char* name, const char* doc, bool Scenario::*field) {
  return {name, doc, [=](Scenario& s, const std::string& k, const std::string& v) {
            s.*field = boolean(k, v);
          }};
}

template <typename E>
Key choice(const char* name, const char* doc, E Scenario::*field,
           std::vector<std::pair<const char*, E>> values) {
  return {name, doc, [=](Scenario& s, const std::string& k, const std::string& v) {
            std::string all;
            for (const auto& [text, e] : values) {
              if (v == text) {
                s.*field = e;
                return;
              }
              all += all.empty() ? text : std::string(", ") + text;
            }
            throw ScenarioError("key '" + k + "': '" + v + "' is not one of " + all);
          }};
}

const std::vector<Key>& keys() {
  static const std::vector<Key> all = {
      {"name", "scenario name",
       [](Scenario& s, const std::string&, const std::string& v) { s.name = v; }},
      {"environment", "environment file layered beneath (reference, ideal)",
       [](Scenario& s, const std::string&, const std::string& v) { s.environment = v; }},
      num("duration_s", "simulated time, s", &Scenario::duration_s, 0.1, 7200),
      {"seed", "random seed (noise, gusts, clutter)",
       [](Scenario& s, const std::string& k, const std::string& v) {
         s.seed = static_cast<uint64_t>(number(k, v, 0, 9.0e15));
       }},
      choice("leader.mode", "firmware (the leader ELF under simavr) or fixed (pattern on a stand)",
             &Scenario::leader_mode,
             {{"firmware", LeaderMode::Firmware}, {"fixed", LeaderMode::Fixed}}),
      choice("leader.shape", "hover, line, circle, figure-eight", &Scenario::shape,
             {{"hover", LeaderShape::Hover},
              {"line", LeaderShape::Line},
              {"circle", LeaderShape::Circle},
              {"figure-eight", LeaderShape::FigureEight}}),
      num("leader.altitude_m", "leader flight height (fixed: pattern origin height), m",
          &Scenario::leader_altitude_m, 0.3, 2.5),
      num("leader.hover_time_s", "hover figure: time at the point, s",
          &Scenario::leader_hover_time_s, 0, 600),
      num("leader.speed_m_s", "cruise speed along the figure, m/s", &Scenario::leader_speed_m_s,
          0.05, 2),
      num("leader.settle_s", "leader hover before and after the figure, s",
          &Scenario::leader_settle_s, 0, 30),
      {"leader.cycles", "line cycles / circle or eight rounds (0: firmware default)",
       [](Scenario& s, const std::string& k, const std::string& v) {
         s.leader_cycles = static_cast<int>(number(k, v, 0, 50));
       }},
      {"follower.controller", "paper or improved",
       [](Scenario& s, const std::string& k, const std::string& v) {
         if (v != "paper" && v != "improved")
           throw ScenarioError("key '" + k + "': '" + v + "' is not one of paper, improved");
         s.controller = v;
       }},
      {"follower.config", "follower.yaml path, relative to the repository ('' = built-in defaults)",
       [](Scenario& s, const std::string&, const std::string& v) { s.follower_config = v; }},
      num("follower.start_offset_x_m", "start position minus setpoint, pattern x, m",
          &Scenario::start_offset_x_m, -2, 2),
      num("follower.start_offset_y_m", "start position minus setpoint, pattern y, m",
          &Scenario::start_offset_y_m, -2, 2),
      num("follower.start_offset_z_m", "start height offset (applied by the follower's climb), m",
          &Scenario::start_offset_z_m, -1, 1),
      num("follower.start_s", "operator Start (take off, follow) at, s",
          &Scenario::follower_start_s, 0, 600),
      num("follower.start_yaw_deg", "start yaw relative to the leader, deg",
          &Scenario::start_yaw_deg, -45, 45),
      num("latency.navdata_ms", "drone -> proxy navdata delay, ms", &Scenario::navdata_delay_ms, 0,
          1000),
      num("latency.at_ms", "proxy -> drone AT command delay, ms", &Scenario::at_delay_ms, 0, 1000),
      num("latency.exposure_ms", "sensor exposure (motion blur), ms", &Scenario::exposure_ms, 0,
          16),
      num("latency.readout_ms", "mid-exposure to frame in memory, ms", &Scenario::readout_ms, 0,
          200),
      num("latency.processing_ms", "frame in memory to command sent, ms", &Scenario::processing_ms,
          0, 200),
      num("camera.rate_hz", "frame rate, Hz", &Scenario::frame_rate_hz, 1, 120),
      num("camera.read_noise_dn8", "read noise, DN (8 bit)", &Scenario::read_noise_dn8, 0, 10),
      flag("camera.photon_noise", "photon (shot) noise on/off", &Scenario::photon_noise),
      num("camera.psf_sigma_px", "optics blur (Gaussian sigma), px", &Scenario::psf_sigma_px, 0, 4),
      {"camera.clutter", "random background objects",
       [](Scenario& s, const std::string& k, const std::string& v) {
         s.clutter = static_cast<int>(number(k, v, 0, 64));
       }},
      flag("camera.render_region", "render only around the markers (bit-identical there)",
           &Scenario::render_region),
      num("odometry.velocity_noise_m_s", "white noise on reported vx, vy, m/s",
          &Scenario::velocity_noise_m_s, 0, 1),
      num("odometry.velocity_bias_walk_m_s", "bias random walk, m/s per sqrt(s)",
          &Scenario::velocity_bias_walk_m_s, 0, 1),
      num("odometry.velocity_bias_max_m_s", "bias bound, m/s", &Scenario::velocity_bias_max_m_s, 0,
          1),
      num("odometry.yaw_drift_rad_s", "gyro drift of the reported yaw, rad/s",
          &Scenario::yaw_drift_rad_s, 0, 0.1),
      num("gusts.sd_m_s", "Gauss-Markov wind, standard deviation per axis, m/s",
          &Scenario::gust_sd_m_s, 0, 5),
      num("gusts.tau_s", "Gauss-Markov wind correlation time, s", &Scenario::gust_tau_s, 0.1, 60),
      choice("metrics.table", "paper table reproduced: none, I, II, III, IV", &Scenario::table,
             {{"none", PaperTable::None},
              {"I", PaperTable::PoseI},
              {"II", PaperTable::HoverII},
              {"III", PaperTable::LineIII},
              {"IV", PaperTable::CircleIV}}),
      num("metrics.skip_s", "skipped after the measuring window opens, s",
          &Scenario::metrics_skip_s, 0, 600),
      num("log.period_ms", "log row period (0: one row per frame), ms", &Scenario::log_period_ms, 0,
          10000),
  };
  return all;
}

// Bounds on the walk: an alias can make the node graph cyclic (`a: &x {b: *x}`) or
// exponential (maps of aliases of maps); the deepest key has two levels.
constexpr int kMaxDepth = 16;
constexpr int kMaxNodes = 10000;

void flatten(const YAML::Node& n, const std::string& prefix, const std::string& source, int depth,
             int* nodes_left, FlatYaml* out) {
  const std::string where = source + ": " + (prefix.empty() ? "top level" : "key '" + prefix + "'");
  if (depth > kMaxDepth)
    throw ScenarioError(where + ": nested deeper than " + std::to_string(kMaxDepth));
  if (--*nodes_left < 0)
    throw ScenarioError(source + ": more than " + std::to_string(kMaxNodes) + " keys (aliases?)");
  if (n.IsMap()) {
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) throw ScenarioError(where + ": a key must be a plain name");
      const std::string& key = kv.first.Scalar();
      flatten(kv.second, prefix.empty() ? key : prefix + "." + key, source, depth + 1, nodes_left,
              out);
    }
  } else if (n.IsScalar()) {
    (*out)[prefix] = n.Scalar();
  } else if (n.IsNull()) {
    (*out)[prefix] = "";
  } else {
    throw ScenarioError(source + ": key '" + prefix + "': expected a value or a map, not a list");
  }
}

// Suggests the known key with the same stem when only the unit suffix differs.
std::string hint(const std::string& key) {
  const auto stem = [](const std::string& k) {
    const size_t u = k.rfind('_');
    return u == std::string::npos ? k : k.substr(0, u);
  };
  for (const Key& k : keys())
    if (stem(k.name) == stem(key))
      return " (did you mean '" + std::string(k.name) + "'? the unit is part of the key)";
  return "";
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ScenarioError("cannot read scenario file '" + path + "'");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

FlatYaml flatten_yaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source + ": not valid YAML: " + e.msg);
  }
  FlatYaml out;
  if (root.IsNull()) return out;
  if (!root.IsMap()) throw ScenarioError(source + ": expected a map of keys");
  int nodes_left = kMaxNodes;
  flatten(root, "", source, 0, &nodes_left, &out);
  return out;
}

void apply_override(const std::string& a, FlatYaml* flat) {
  const size_t eq = a.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError("--set '" + a + "': expected key=value, e.g. latency.at_ms=50");
  (*flat)[a.substr(0, eq)] = a.substr(eq + 1);
}

Scenario scenario_from_flat(const FlatYaml& flat) {
  Scenario s;
  for (const auto& [key, value] : flat) {
    const Key* k = nullptr;
    for (const Key& c : keys())
      if (key == c.name) k = &c;
    if (!k) throw ScenarioError("unknown key '" + key + "'" + hint(key));
    k->set(s, key, value);
  }
  return s;
}

std::vector<std::pair<std::string, std::string>> scenario_keys() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Key& k : keys())
    out.emplace_back(k.name, k.doc);
  return out;
}

Scenario load_scenario(const std::string& name_or_path, const std::string& dir,
                       const std::vector<std::string>& overrides) {
  const bool is_path =
      name_or_path.find('/') != std::string::npos ||
      (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".yaml");
  const std::string path = is_path ? name_or_path : dir + "/" + name_or_path + ".yaml";
  const std::string base_dir =
      is_path ? path.substr(0, path.rfind('/') == std::string::npos ? 0 : path.rfind('/')) : dir;
  const FlatYaml own = flatten_yaml(read_file(path), path);
  FlatYaml ov;
  for (const auto& o : overrides)
    apply_override(o, &ov);
  // The environment may itself be overridden on the command line.
  std::string env = own.count("environment") ? own.at("environment") : "reference";
  if (ov.count("environment")) env = ov.at("environment");
  FlatYaml merged;
  if (!env.empty() && env != "none") {
    const std::string env_path = (base_dir.empty() ? "." : base_dir) + "/" + env + ".yaml";
    merged = flatten_yaml(read_file(env_path), env_path);
  }
  for (const auto& kv : own)
    merged[kv.first] = kv.second;
  for (const auto& kv : ov)
    merged[kv.first] = kv.second;
  merged["environment"] = env;
  if (!merged.count("name")) merged["name"] = name_or_path;
  return scenario_from_flat(merged);
}

const char* to_string(LeaderShape s) {
  switch (s) {
    case LeaderShape::Hover:
      return "hover";
    case LeaderShape::Line:
      return "line";
    case LeaderShape::Circle:
      return "circle";
    case LeaderShape::FigureEight:
      return "figure-eight";
  }
  return "?";
}

const char* to_string(PaperTable t) {
  switch (t) {
    case PaperTable::None:
      return "none";
    case PaperTable::PoseI:
      return "I";
    case PaperTable::HoverII:
      return "II";
    case PaperTable::LineIII:
      return "III";
    case PaperTable::CircleIV:
      return "IV";
  }
  return "?";
}

}  // namespace tandem::sim
