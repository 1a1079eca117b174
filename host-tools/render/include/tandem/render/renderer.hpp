// The camera renderer: Scene -> 8-bit raw Bayer (or YUYV) frame + GroundTruth.
//
// Pipeline (docs/vision.md, "Renderer"): far field (room and clutter, one sample per pixel,
// 2x2 on clutter, at mid-exposure; motion-blurred as a whole along the image motion of
// a point 4 m ahead) -> near field (leader hull and balls, ray-cast at S sub-frames over
// the exposure, 4x4 supersampled within 2.5 px of a ball's silhouette) -> Gaussian PSF ->
// Bayer sampling, photon/read/fixed-pattern noise, 10-bit ADC, top 8 bits.
// Deterministic: the same Scene gives the same bytes.
#pragma once

#include <stdint.h>

#include <array>
#include <vector>

#include "tandem/render/ground_truth.hpp"
#include "tandem/render/scene.hpp"

namespace tandem::render {

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Bytes of one frame: width*height (Bayer) or width*height*2 (YUYV).
  static size_t frame_bytes(const Scene& scene);
  // Renders into `out` (frame_bytes(scene) bytes). Throws std::invalid_argument on a
  // wrong buffer size or an odd image size.
  GroundTruth render(const Scene& scene, uint8_t* out, size_t out_bytes);
  std::vector<uint8_t> render(const Scene& scene, GroundTruth* truth);

  // The last frame's radiance before the sensor (electrons per second per pixel, after
  // the PSF), channel 0..2 (R, G, B), row-major.
  const std::vector<float>& radiance(int channel) const;
  // The clutter of the last frame (placed at random from the seed, plus extra_clutter).
  const std::vector<ClutterObject>& clutter() const;

 private:
  struct Impl;
  Impl* impl_;
};

// The clutter render() places at random for this scene (from its seed and camera pose),
// e.g. to keep it fixed over a sequence through Scene::extra_clutter.
std::vector<ClutterObject> random_clutter(const Scene& scene);

}  // namespace tandem::render
