# Follower configuration (docs/follower.md lists every key). Units are the last part of
# each key: _m metres, _ms milliseconds, _hz hertz, _deg degrees, _per_s 1/s; PCMD
# outputs are fractions (_frac) of the drone's maxima (roll/pitch of euler_angle_max,
# gaz of control_vz_max, yaw of control_yaw); gains are fractions per metre (_frac_per_m),
# per metre-second (_frac_per_m_s), per metre/second (_frac_s_per_m) or per radian.
# Gains: derived from the drone model's step response (docs/follower.md, control).
pipeline:
  track: true              # detector tracking after a frame with three markers
  use_history: true        # previous good pose for continuity
  max_history_ms: 100
  centre: subpixel         # subpixel | bbox
  solver: inscribed-angle  # inscribed-angle | lambda-twist | ding
  use_imu_gravity: true    # "up" from NavState roll/pitch (else the camera mount's)
  max_imu_age_ms: 100      # an older NavState is not used for it
filter:
  kind: low-pass           # low-pass (paper) | alpha-beta
  position_cutoff_hz: 4.0
  velocity_cutoff_hz: 2.0
  yaw_cutoff_hz: 6.0
  reset_after_ms: 300
control:
  variant: paper           # paper | improved
  setpoint:                # follower in the leader's pattern frame (x back, y right, z up)
    x_m: 1.6
    y_m: 0.0
    z_m: 0.0
  roll:                    # lateral (body y) error -> roll
    kp_frac_per_m: 1.10
    ki_frac_per_m_s: 0.0
    kd_frac_s_per_m: 1.18
    integral_limit_frac: 0.2
    output_limit_frac: 1.0
  pitch:                   # longitudinal (body x) error -> pitch
    kp_frac_per_m: 1.10
    ki_frac_per_m_s: 0.0
    kd_frac_s_per_m: 1.18
    integral_limit_frac: 0.2
    output_limit_frac: 1.0
  height:                  # height error -> gaz
    kp_frac_per_m: 2.6
    ki_frac_per_m_s: 0.0
    kd_frac_s_per_m: 2.9
    integral_limit_frac: 0.2
    output_limit_frac: 1.0
  yaw:                     # pattern bearing -> yaw rate (PD)
    kp_frac_per_rad: 1.7
    kd_frac_s_per_rad: 0.05
    output_limit_frac: 1.0
  latency_ms: 50           # improved: capture -> command effect, predicted over
  max_prediction_ms: 150
  feed_forward_frac: 1.0   # improved: share of the leader-velocity feed-forward
  drone:
    euler_angle_max_deg: 12
    drag_per_s: 0.58
supervisor:
  lost_hover_ms: 100       # hover this long after the last good pose
  lost_land_ms: 5000       # land this long after it
  max_pose_age_ms: 100     # never command from an older pose
  takeoff_timeout_ms: 10000
  acquire_timeout_ms: 15000
  navstate_timeout_ms: 500 # no NavState this long while airborne: hover, resume when back
  navstate_land_ms: 2500   # this long: land (outlasts the AR.Drone's 2 s com watchdog)
  land_on_low_battery: true
