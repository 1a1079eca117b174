# The leader's marker (pattern frame: origin midway between the outer balls, x towards
# the leader's back, y to its right, z up; metres). The paper's 22 cm x 10 cm triangle.
left: [0.0, -0.11, 0.0]
middle: [0.10, 0.0, 0.0]
right: [0.0, 0.11, 0.0]
ball_radius_m: 0.020
# Where the pattern sits on the leader (body frame FRD: x forward, y right, z down):
# rotated 180 deg about the body y axis (x back, z up), 12 cm above the hull centre.
leader_from_pattern:
  rotation_matrix: [-1, 0, 0, 0, 1, 0, 0, 0, -1]
  translation_m: [0.0, 0.0, -0.12]
