#include "pose_truth.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "truth_labels.hpp"

namespace tandem::cli {

void PoseTruthTable::add(const std::string& path, bool have_pose, const Eigen::Vector3d& p,
                         double yaw) {
  const std::string tj = json_beside(path);
  std::ifstream in(tj);
  if (!in) {
    ++no_truth_;
    return;
  }
  Eigen::Vector3d t;
  double t_yaw;
  try {
    nlohmann::json j;
    in >> j;
    const auto& f = j.at("pose").at("follower_in_pattern_m");
    t = Eigen::Vector3d(f.at(0).get<double>(), f.at(1).get<double>(), f.at(2).get<double>());
    t_yaw = j.at("pose").at("relative_yaw_rad").get<double>();
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "tandem pose: " << tj << ": no pose truth (" << e.what() << ")\n";
    ++no_truth_;
    return;
  }
  if (!have_pose) {
    ++no_pose_;
    return;
  }
  const double dyaw = std::remainder(yaw - t_yaw, 2 * M_PI);
  err_.emplace_back(p.x() - t.x(), p.y() - t.y(), p.z() - t.z(), dyaw);
}

void PoseTruthTable::print(std::ostream& out) const {
  out << "pose against truth: " << err_.size() << " frames compared, " << no_pose_
      << " with truth but no ok pose, " << no_truth_ << " without truth\n";
  if (err_.empty()) return;
  const char* names[4] = {"x (cm)", "y (cm)", "z (cm)", "yaw (deg)"};
  const double scale[4] = {100, 100, 100, 180 / M_PI};
  out << "axis        RMSE     mean      std   max |e|\n";
  for (int k = 0; k < 4; ++k) {
    double s = 0, s2 = 0, mx = 0;
    for (const auto& e : err_) {
      const double v = e[k] * scale[k];
      s += v;
      s2 += v * v;
      mx = std::max(mx, std::fabs(v));
    }
    const double n = double(err_.size()), mean = s / n;
    const double sd = std::sqrt(std::max(0.0, s2 / n - mean * mean));
    out << std::left << std::setw(10) << names[k] << std::right << std::fixed
        << std::setprecision(3) << std::setw(8) << std::sqrt(s2 / n) << std::setw(9) << mean
        << std::setw(9) << sd << std::setw(9) << mx << "\n";
  }
}

}  // namespace tandem::cli
