# Table II: the leader hovers for 50 s (its firmware's hover figure), the follower holds
# 1.6 m behind at the same height; the vision estimate against the setpoint.
name: hover
environment: reference
duration_s: 70
leader:
  mode: firmware
  shape: hover
  altitude_m: 1.2
  hover_time_s: 50
metrics:
  table: II
  skip_s: 0
