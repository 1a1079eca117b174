leader:
  shape: spiral
  speed_mm_s: 3
camera: [1, 2]
