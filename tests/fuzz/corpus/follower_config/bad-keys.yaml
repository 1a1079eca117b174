filter:
  position_cutoff_khz: 4
  kind: kalman
control:
  roll: 3
  setpoint: {x_m: 9, y_m: .nan}
supervisor:
  lost_hover_ms: 500
  lost_land_ms: 400
