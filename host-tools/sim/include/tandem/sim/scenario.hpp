// A closed-loop simulation scenario (docs/simulation.md lists every key, its unit and its
// source): the leader's mission, the follower's start and controller, latencies, camera,
// odometry noise and gusts. Loaded from strict YAML: a scenario file names an
// environment file (reference, ideal) whose keys it overrides; `--set key=value`
// overrides both. Units are part of the key names (`duration_s`, `at_ms`); an unknown
// key, a wrong unit suffix or a value that is not a number in range throws
// ScenarioError with one line naming the key.
#pragma once

#include <stdint.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace tandem::sim {

struct ScenarioError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum class LeaderMode : uint8_t { Firmware, Fixed };
// The leader firmware's figures (its `shape` parameter).
enum class LeaderShape : uint8_t { Hover = 0, Line = 1, Circle = 2, FigureEight = 3 };
// Which paper table the scenario reproduces (what the error is measured against).
enum class PaperTable : uint8_t { None, PoseI, HoverII, LineIII, CircleIV };

struct Scenario {
  std::string name;
  std::string environment;  // the environment file it was layered on
  double duration_s = 60;
  uint64_t seed = 1;
  // Leader.
  LeaderMode leader_mode = LeaderMode::Firmware;
  LeaderShape shape = LeaderShape::Hover;
  double leader_altitude_m = 1.2;   // firmware altitude_mm; fixed: pattern origin height
  double leader_hover_time_s = 10;  // firmware hover_time_s (shape hover)
  double leader_speed_m_s = 0.5;    // firmware speed_mm_s
  double leader_settle_s = 10;      // firmware settle_time_ms: the follower acquires meanwhile
  int leader_cycles = 0;            // line cycles / circle or eight rounds (0: firmware default)
  // Follower.
  std::string controller = "paper";  // paper | improved (follower.yaml's variant)
  std::string follower_config;       // follower.yaml path ("" = defaults)
  double start_offset_x_m = 0.3, start_offset_y_m = -0.2,
         start_offset_z_m = 0;  // from the setpoint
  double start_yaw_deg = 5;
  double follower_start_s = 4;  // operator Start (the leader is up by then)
  // Latencies (explicit delay lines).
  double navdata_delay_ms = 30;  // drone -> proxy navdata
  double at_delay_ms = 30;       // proxy -> drone AT commands
  double exposure_ms = 5;        // sensor exposure (motion blur), capture at mid-exposure
  double readout_ms = 8;         // mid-exposure to the frame in memory
  double processing_ms = 10;     // frame in memory to the command leaving the follower
  // Camera and rendering.
  double frame_rate_hz = 60;
  double read_noise_dn8 = 0.5;
  bool photon_noise = true;
  double psf_sigma_px = 1.2;
  int clutter = 6;
  bool render_region = true;  // draw only around the markers (bit-identical there)
  // Odometry (both drones' visual odometry) and air.
  double velocity_noise_m_s = 0.015;
  double velocity_bias_walk_m_s = 0.004;  // per sqrt(s)
  double velocity_bias_max_m_s = 0.03;
  double yaw_drift_rad_s = 0.0006;
  double gust_sd_m_s = 0.1;  // Gauss-Markov wind, per axis
  double gust_tau_s = 2.0;
  // Metrics.
  PaperTable table = PaperTable::None;
  double metrics_skip_s = 3;  // after the window opens
  // Log.
  double log_period_ms = 0;  // 0: one row per frame
};

// Flat `a.b.c` -> value text, in file order of first appearance.
using FlatYaml = std::map<std::string, std::string>;

FlatYaml flatten_yaml(const std::string& text, const std::string& source);
// Applies `key=value` (a --set argument); throws ScenarioError if malformed.
void apply_override(const std::string& assignment, FlatYaml* flat);
// Builds the scenario from the merged keys; throws ScenarioError on unknown keys, units
// or values.
Scenario scenario_from_flat(const FlatYaml& flat);
// Every key the loader knows, with its unit and meaning (for docs and error hints).
std::vector<std::pair<std::string, std::string>> scenario_keys();

// Loads `name_or_path` (a scenario name in `dir`, or a .yaml path), layers it on its
// environment file from the same directory, then the overrides.
Scenario load_scenario(const std::string& name_or_path, const std::string& dir,
                       const std::vector<std::string>& overrides);

const char* to_string(LeaderShape s);
const char* to_string(PaperTable t);

}  // namespace tandem::sim
