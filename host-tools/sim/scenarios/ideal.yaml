# No latency, no noise: the same loop with perfect timing and sensors, for comparison.
# (The exposure stays: it sets the image brightness; its motion blur is not noise.)
latency:
  navdata_ms: 0
  at_ms: 0
  exposure_ms: 5
  readout_ms: 0
  processing_ms: 0
camera:
  rate_hz: 60
  read_noise_dn8: 0
  photon_noise: false
  psf_sigma_px: 1.2
  clutter: 6
  render_region: true
odometry:
  velocity_noise_m_s: 0
  velocity_bias_walk_m_s: 0
  velocity_bias_max_m_s: 0
  yaw_drift_rad_s: 0
gusts:
  sd_m_s: 0
  tau_s: 2
follower:
  config: follower/config/follower.yaml   # gains, filter, supervisor (engineer B's)
  controller: paper
