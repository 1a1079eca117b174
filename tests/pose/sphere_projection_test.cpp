// The sphere-centre projection bias: the closed form against a sampled silhouette, its
// inverse, and the magnitudes of vision.md 5.5.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "tandem/pose/sphere_projection.hpp"
#include "tandem/pose/synthetic_scenes.hpp"

using namespace tandem;
using namespace tandem::pose;

TEST_CASE("ellipse centre of a sphere's image: closed form vs sampled silhouette",
          "[pose][sphere]") {
  // A pinhole camera (no distortion) so that the silhouette is exactly the ellipse.
  const camera::CameraModel pinhole(camera::Intrinsics{}, camera::Distortion{});
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-0.5, 0.5), dist(0.3, 3);
  for (int c = 0; c < 200; ++c) {
    const Eigen::Vector3d centre =
        Eigen::Vector3d(u(rng), 0.8 * u(rng), 1.0).normalized() * dist(rng);
    const double rho = std::asin(0.02 / centre.norm());
    const Eigen::Vector2d n(centre.x() / centre.z(), centre.y() / centre.z());
    const Eigen::Vector2d model = pinhole.normalized_to_pixel(sphere_image_centre(n, rho));
    const Eigen::Vector2d sampled = synthetic::blob_centre_px(pinhole, centre, 0.02, 20000);
    CHECK((model - sampled).norm() < 2e-4);  // px; the sampling's own resolution
    CHECK((sphere_centre_from_image_centre(sphere_image_centre(n, rho), rho) - n).norm() < 1e-14);
  }
}

TEST_CASE("bias magnitudes of vision.md 5.5", "[pose][sphere]") {
  const double f = 600, theta = 20.0 * M_PI / 180;
  const Eigen::Vector2d n(std::tan(theta), 0);
  for (auto [d, expected] : {std::pair{1.0, 0.10}, std::pair{0.5, 0.40}}) {
    const double rho = std::asin(0.02 / d);
    const double bias_px = f * (sphere_image_centre(n, rho) - n).norm();
    INFO("distance " << d);
    CHECK(bias_px == Approx(expected).epsilon(0.05));
    // The small-angle form f rho^2 tan(theta) sec^2(theta).
    CHECK(bias_px ==
          Approx(f * rho * rho * std::tan(theta) / std::pow(std::cos(theta), 2)).epsilon(0.01));
  }
  CHECK(sphere_image_centre(Eigen::Vector2d::Zero(), 0.1) ==
        Eigen::Vector2d::Zero());  // on axis: none
}

TEST_CASE("blob centre through the distorted lens: 32 rays against 20 000", "[pose][sphere]") {
  const camera::CameraModel cam = camera::CameraModel::reference();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.5, 0.5), dist(0.3, 5);
  double worst_bbox = 0, worst_centroid = 0, worst_bias = 0;
  for (int c = 0; c < 300; ++c) {
    const Eigen::Vector3d centre =
        Eigen::Vector3d(u(rng), 0.75 * u(rng), 1.0).normalized() * dist(rng);
    Eigen::Vector2d projected;
    REQUIRE(cam.project(centre, &projected));
    const Eigen::Vector2d bbox = blob_centre_px(cam, centre, 0.02, BlobCentre::BoundingBox);
    const Eigen::Vector2d centroid = blob_centre_px(cam, centre, 0.02, BlobCentre::Centroid);
    worst_bbox =
        std::max(worst_bbox, (bbox - synthetic::blob_centre_px(cam, centre, 0.02, 20000)).norm());
    worst_centroid = std::max(
        worst_centroid, (centroid - synthetic::blob_centroid_px(cam, centre, 0.02, 20000)).norm());
    worst_bias = std::max(worst_bias, (bbox - projected).norm());
  }
  CHECK(worst_bbox < 1e-3);
  CHECK(worst_centroid < 2e-3);
  // The barrel lens nearly cancels the pinhole bias (0.66 px at 0.5 m and 28 degrees off
  // axis, about 2 px at 0.3 m): what remains is below 0.15 px from 0.3 m.
  CHECK(worst_bias < 0.15);
}
