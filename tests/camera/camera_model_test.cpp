// Camera model: distortion round trips over the whole image, projection, YAML loading.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "tandem/camera/camera_model.hpp"

using tandem::camera::CameraModel;

TEST_CASE("undistort inverts distort over the whole reference image", "[camera]") {
  const CameraModel cam = CameraModel::reference();
  double worst = 0;
  for (int v = 0; v < 480; v += 4) {
    for (int u = 0; u < 640; u += 4) {
      const Eigen::Vector2d px(u, v);
      Eigen::Vector2d und;
      REQUIRE(cam.undistort(cam.pixel_to_normalized(px), &und));
      const Eigen::Vector2d back = cam.normalized_to_pixel(cam.distort(und));
      worst = std::max(worst, (back - px).norm());
    }
  }
  CHECK(worst < 1e-9);
}

TEST_CASE("project and pixel_to_bearing are inverse", "[camera]") {
  const CameraModel cam = CameraModel::reference();
  const Eigen::Vector3d p(0.3, -0.2, 1.6);
  Eigen::Vector2d px;
  REQUIRE(cam.project(p, &px));
  CHECK((cam.pixel_to_bearing(px) - p.normalized()).norm() < 1e-12);
  CHECK_FALSE(cam.project(Eigen::Vector3d(0, 0, -1), &px));
}

TEST_CASE("camera_info YAML: the shipped reference file and bad input", "[camera]") {
  std::ifstream in(std::string(TANDEM_SOURCE_DIR) + "/follower/config/camera_info.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const CameraModel cam = tandem::camera::parse_camera_info_yaml(ss.str(), "camera_info.yaml");
  const CameraModel ref = CameraModel::reference();
  CHECK(cam.intrinsics().fx == ref.intrinsics().fx);
  CHECK(cam.intrinsics().cy == ref.intrinsics().cy);
  CHECK(cam.distortion().k1 == ref.distortion().k1);
  CHECK(cam.distortion().p2 == ref.distortion().p2);
  auto fails_with = [](const std::string& yaml, const std::string& what) {
    try {
      tandem::camera::parse_camera_info_yaml(yaml, "bad.yaml");
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      return msg.rfind("bad.yaml: ", 0) == 0 && msg.find(what) != std::string::npos;
    }
    return false;
  };
  CHECK(fails_with("image_width: [", "malformed YAML"));
  CHECK(fails_with("image_width: 640\nimage_height: 480\n", "camera_matrix"));
  CHECK(fails_with("image_width: 640\nimage_height: 480\ncamera_matrix: {data: [1, 2]}\n",
                   "at least 9"));
  CHECK(fails_with("image_width: x\nimage_height: 480\n", "bad value"));
  CHECK(fails_with("- 1\n- 2\n", "mapping"));
}

TEST_CASE("camera_info YAML: non-finite and implausible numbers are refused", "[camera][safety]") {
  const std::string good_k = "[500, 0, 320, 0, 500, 240, 0, 0, 1]";
  auto doc = [](const std::string& k, const std::string& d, int w = 640) {
    return "image_width: " + std::to_string(w) + "\nimage_height: 480\ncamera_matrix: {data: " + k +
           "}\ndistortion_coefficients: {data: " + d + "}\n";
  };
  auto error = [](const std::string& yaml) -> std::string {
    try {
      tandem::camera::parse_camera_info_yaml(yaml, "bad.yaml");
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  CHECK(error(doc(good_k, "[0.1, -0.2, 0, 0, 0]")).empty());
  const std::pair<std::string, std::string> cases[] = {
      {doc("[.inf, 0, 320, 0, 500, 240, 0, 0, 1]", "[0, 0, 0, 0]"), "non-finite"},
      {doc("[.nan, 0, 320, 0, 500, 240, 0, 0, 1]", "[0, 0, 0, 0]"), "non-finite"},
      {doc("[1e308, 0, 320, 0, 500, 240, 0, 0, 1]", "[0, 0, 0, 0]"), "focal lengths"},
      {doc("[500, 0, 1e308, 0, 500, 240, 0, 0, 1]", "[0, 0, 0, 0]"), "principal point"},
      {doc(good_k, "[.inf, 0, 0, 0]"), "non-finite"},
      {doc(good_k, "[-.inf, 0, 0, 0]"), "non-finite"},
      {doc(good_k, "[.nan, 0, 0, 0]"), "non-finite"},
      {doc(good_k, "[1e308, 0, 0, 0]"), "distortion coefficients"},
      {doc(good_k, "[0, 0, 0, 0]", 1000000), "image size"},
  };
  for (const auto& [yaml, what] : cases) {
    CAPTURE(yaml);
    const std::string e = error(yaml);
    CHECK(e.rfind("bad.yaml: ", 0) == 0);
    CHECK(e.find(what) != std::string::npos);
  }
}
