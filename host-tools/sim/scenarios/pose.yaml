# Table I: the follower hovers 1.6 m behind a fixed pattern at 1.2 m for 10 min; the
# vision estimate against the truth. (make demo runs 60 s of it: duration_s=60.)
name: pose
environment: reference
duration_s: 600
leader:
  mode: fixed
  altitude_m: 1.2
follower:
  start_s: 0.5
metrics:
  table: I
  skip_s: 5
