# Table IV: the leader flies a 2 m diameter circle five times, the pattern facing the centre.
name: circle
environment: reference
duration_s: 100
leader:
  mode: firmware
  shape: circle
  altitude_m: 1.2
  speed_m_s: 0.5
metrics:
  table: IV
  skip_s: 0
