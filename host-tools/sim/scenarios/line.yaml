# Table III: the leader flies a 1.5 m line sideways six times (its firmware's line figure).
name: line
environment: reference
duration_s: 80
leader:
  mode: firmware
  shape: line
  altitude_m: 1.2
  speed_m_s: 0.5
metrics:
  table: III
  skip_s: 0
