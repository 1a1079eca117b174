# Beyond the paper: the leader flies a 2 m x 1 m figure-eight three times.
name: figure-eight
environment: reference
duration_s: 80
leader:
  mode: firmware
  shape: figure-eight
  altitude_m: 1.2
  speed_m_s: 0.5
metrics:
  table: none
  skip_s: 0
