// The analytic sphere image: the silhouette ellipse and its centre bias.
#include <catch2/catch.hpp>
#include <cmath>

#include "tandem/render/sphere_projection.hpp"

using tandem::camera::CameraModel;
using tandem::render::ellipse_centre_bias_normalized;
using tandem::render::sphere_silhouette;

namespace {
CameraModel pinhole() {
  return CameraModel({}, {});
}
}  // namespace

TEST_CASE("sphere on the optical axis: a centred circle of radius f tan(asin(r/d))", "[render]") {
  const auto s = sphere_silhouette(pinhole(), {0, 0, 1.0}, 0.02);
  REQUIRE(s.valid);
  const double rho = std::tan(std::asin(0.02));
  CHECK(s.ellipse_centre_n.norm() < 1e-12);
  CHECK(s.semi_axes_n.x() == Approx(rho).epsilon(1e-9));
  CHECK(s.semi_axes_n.y() == Approx(rho).epsilon(1e-9));
  CHECK(s.area_px2 == Approx(M_PI * 600 * 600 * rho * rho).epsilon(1e-3));
  CHECK((s.centroid_px - Eigen::Vector2d(319.5, 239.5)).norm() < 1e-9);
}

TEST_CASE("off-axis sphere: ellipse centre bias matches the closed form and the small-angle law",
          "[render]") {
  const CameraModel cam = pinhole();
  for (double theta_deg : {5.0, 10.0, 20.0, 25.0}) {
    for (double d : {0.5, 1.0, 2.0}) {
      const double th = theta_deg * M_PI / 180;
      const Eigen::Vector3d c = d * Eigen::Vector3d(std::sin(th), 0, std::cos(th));
      const auto s = sphere_silhouette(cam, c, 0.02);
      REQUIRE(s.valid);
      const double exact = ellipse_centre_bias_normalized(th, 0.02, d);
      CHECK(s.ellipse_centre_n.x() - std::tan(th) == Approx(exact).epsilon(1e-7));
      CHECK(std::fabs(s.ellipse_centre_n.y()) < 1e-12);
      // vision.md 5.5: about f rho^2 tan(theta) sec^2(theta), rho = r / d.
      const double rho = 0.02 / d;
      const double law = rho * rho * std::tan(th) / (std::cos(th) * std::cos(th));
      CHECK(exact == Approx(law).epsilon(0.02));
      // The major axis lies along the radial direction.
      CHECK(s.semi_axes_n.x() > s.semi_axes_n.y());
    }
  }
  // The documented example: 40 mm ball at 1 m, 20 degrees off axis: about 0.10 px.
  CHECK(600 * ellipse_centre_bias_normalized(20 * M_PI / 180, 0.02, 1.0) ==
        Approx(0.10).margin(0.01));
}

TEST_CASE("a sphere reaching the camera plane has no silhouette", "[render]") {
  CHECK_FALSE(sphere_silhouette(pinhole(), {0, 0, 0.015}, 0.02).valid);
  CHECK_FALSE(sphere_silhouette(pinhole(), {0, 0, -1}, 0.02).valid);
}
