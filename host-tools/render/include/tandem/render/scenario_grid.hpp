// The scenario grid for robustness tests of the detector (docs/vision.md, "Scenario
// grid"): what a real camera sees beyond the reference scenario. Each factor (light
// direction, fill light, exposure, colour temperature of the light, sensor gain, Bayer
// phase, motion blur, a rotor guard in front of one ball) has a few levels; a cell fixes
// one factor at one level and draws every other factor uniformly over its whole range,
// so a cell's rate is that level's worst-to-typical mix, not one lucky combination.
#pragma once

#include <stdint.h>

#include <string>
#include <vector>

#include "tandem/render/scene.hpp"

namespace tandem::render {

enum class GridFactor : uint8_t {
  LightAzimuth,       // deg, world NED from north (0: behind the leader, against the camera)
  LightElevation,     // deg above the horizon, 10-90
  FillLight,          // 0 off (low ambient), 1 on (second light from the other side)
  ExposureEv,         // -1..+1 around the reference brightness
  ColourTemperature,  // K, 3000-6500: the light's colour, raw camera (no white balance)
  SensorGain,         // analog gain 1-4 (the light dimmed by as much: same DN, more noise)
  BayerPhase,         // 0 RGGB, 1 GRBG, 2 GBRG, 3 BGGR
  MotionBlurPx,       // image motion of the balls over the exposure, 0-6 px
  Occlusion,          // 0 none, 1 a rotor guard covers 10-30 % of one ball's diameter
};
const char* to_string(GridFactor f);

// Every factor's value for one frame.
struct GridConditions {
  double light_azimuth_deg = 180, light_elevation_deg = 60;
  bool fill_light = true;
  double exposure_ev = 0;
  double colour_temperature_k = 5000;
  double analog_gain = 1;
  vision::PixelFormat format = vision::PixelFormat::BayerRggb;
  double motion_blur_px = 0;
  bool occluded = false;
  double occluded_fraction = 0;  // of the ball's diameter, when occluded
  int occluded_ball = 0;         // 0 left, 1 middle, 2 right
  double distance_m = 1.6;
};

struct GridCell {
  GridFactor factor;
  double level;
  std::string name;  // e.g. "azimuth 45 deg"
};

// The cells: 8 azimuths, 5 elevations, fill off/on, -1/0/+1 EV, 3000/4000/5000/6500 K,
// gain 1/2/4, the four Bayer phases, blur 0/3/6 px, occlusion off/on (34 cells).
std::vector<GridCell> scenario_grid_cells();

// The conditions of frame `seed` of a cell: the cell's factor at its level, the others
// (and the distance, 0.5-3 m) drawn from the seed.
GridConditions draw_grid_conditions(const GridCell& cell, uint64_t seed);

// The scene: the reference hover scenario (hover_scene) at the conditions' distance,
// without its own motion, then the conditions applied. `pattern` false hides the balls
// (false-positive frames; clutter anywhere).
Scene grid_scene(const GridConditions& c, uint64_t seed, bool pattern);

// Colour of a black-body light of temperature `kelvin` on the camera's R, G, B filters
// (Planck's law at 600, 540 and 460 nm), relative to the renderer's reference light
// (5000 K = (1, 1, 1)), normalised to G = 1. 3000 K: (1.42, 1, 0.54); 6500 K: (0.89, 1, 1.23).
Eigen::Vector3d light_colour(double kelvin);

}  // namespace tandem::render
