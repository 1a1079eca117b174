# Reference follower camera (ROS/OpenCV camera_info format): Point Grey Firefly MV,
# 640x480 window of the 752x480 MT9V022, 6 um pixels, 3.6 mm M12 lens (f = 600 px).
image_width: 640
image_height: 480
camera_name: follower
camera_matrix:
  rows: 3
  cols: 3
  data: [600.0, 0.0, 319.5, 0.0, 600.0, 239.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.36, 0.15, 0.00048, -0.0002, 0.0]
