// `tandem pose --truth`: the estimated follower position and relative yaw against the
// ground truth beside each frame (FRAME.json as `tandem render` writes it:
// pose.follower_in_pattern_m, pose.relative_yaw_rad), summed into an RMSE / std / max
// table per axis.
#pragma once

#include <Eigen/Core>
#include <iosfwd>
#include <string>
#include <vector>

namespace tandem::cli {

class PoseTruthTable {
 public:
  // A frame with an ok pose (`have_pose`) or without. Frames without a readable truth file
  // are counted apart (a malformed one is named on stderr).
  void add(const std::string& frame_path, bool have_pose, const Eigen::Vector3d& follower_m,
           double relative_yaw_rad);
  int compared() const { return int(err_.size()); }
  // The table: per axis x, y, z (cm) and yaw (deg): RMSE, mean, std, max |error|.
  void print(std::ostream& out) const;

 private:
  std::vector<Eigen::Vector4d> err_;  // x, y, z (m), yaw (rad)
  int no_pose_ = 0, no_truth_ = 0;
};

}  // namespace tandem::cli
