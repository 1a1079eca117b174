# The reference environment (docs/simulation.md lists each value's source): latencies,
# camera and sensor noise, both drones' visual-odometry noise, light gusts.
latency:
  navdata_ms: 40      # tum_ardrone's default navdata delay
  at_ms: 50           # tum_ardrone's minimum control delay
  exposure_ms: 5      # indoor exposure at 60 Hz (motion blur); capture = mid-exposure
  readout_ms: 10      # rolling readout of a 640x480 frame at 60 Hz, mid-exposure to memory
  processing_ms: 6    # detector + P3P + control on the 700 MHz Cortex-A8 (x86 figure x 100)
camera:
  rate_hz: 60
  read_noise_dn8: 0.5
  photon_noise: true
  psf_sigma_px: 1.2
  clutter: 6
  render_region: true
odometry:
  velocity_noise_m_s: 0.015
  velocity_bias_walk_m_s: 0.004
  velocity_bias_max_m_s: 0.03
  yaw_drift_rad_s: 0.0006
gusts:
  sd_m_s: 0.1
  tau_s: 2
follower:
  config: follower/config/follower.yaml   # gains, filter, supervisor (engineer B's)
  controller: paper
