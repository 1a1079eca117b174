#include <cstdio>

#include "tandem/sim/closed_loop.hpp"

namespace tandem::sim {

std::string log_csv_header() {
  return "t_s,status,state,in_window,pose_valid,est_x_m,est_y_m,est_z_m,est_yaw_rad,"
         "filt_x_m,filt_y_m,filt_z_m,true_x_m,true_y_m,true_z_m,true_yaw_rad,"
         "sp_x_m,sp_y_m,sp_z_m,cmd_roll_frac,cmd_pitch_frac,cmd_gaz_frac,cmd_yaw_frac,"
         "leader_x_m,leader_y_m,leader_alt_m,leader_yaw_rad,leader_odo_x_m,leader_odo_y_m,"
         "leader_sp_x_m,leader_sp_y_m,follower_x_m,follower_y_m,follower_alt_m,"
         "follower_yaw_rad,follower_est_x_m,follower_est_y_m,region\n";
}

void append_log_csv(const LogRow& r, std::string* out) {
  char b[1024];
  const int n = std::snprintf(
      b, sizeof b,
      "%.4f,%s,%s,%d,%d,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.3f,%.3f,%.3f,"
      "%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%"
      "d\n",
      r.t_s, follower::to_string(r.status), follower::to_string(r.state), r.in_window ? 1 : 0,
      r.pose_valid ? 1 : 0, r.est_m.x(), r.est_m.y(), r.est_m.z(), r.est_yaw_rad, r.filtered_m.x(),
      r.filtered_m.y(), r.filtered_m.z(), r.true_m.x(), r.true_m.y(), r.true_m.z(), r.true_yaw_rad,
      r.setpoint_m.x(), r.setpoint_m.y(), r.setpoint_m.z(), r.cmd_roll, r.cmd_pitch, r.cmd_gaz,
      r.cmd_yaw, r.leader_x_m, r.leader_y_m, r.leader_alt_m, r.leader_yaw_rad, r.leader_odo_x_m,
      r.leader_odo_y_m, r.leader_sp_x_m, r.leader_sp_y_m, r.follower_x_m, r.follower_y_m,
      r.follower_alt_m, r.follower_yaw_rad, r.follower_est_x_m, r.follower_est_y_m,
      r.region ? 1 : 0);
  out->append(b, size_t(n));
}

}  // namespace tandem::sim
