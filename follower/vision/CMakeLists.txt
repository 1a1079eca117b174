# Ball-marker detection on raw Bayer (and YUYV) frames: colour LUT, sparse scan, flood
# fill, shape filters, RHT roundness test, sub-pixel centres, tracking. Pure: no I/O,
# no heap allocation per frame (buffers are sized when the Detector is built).
add_library(tandem_vision STATIC
  src/pixel_format.cpp
  src/color_model.cpp
  src/color_lut.cpp
  src/lut_file.cpp
  src/color_calibration.cpp
  src/rht.cpp
  src/white_balance.cpp
  src/pattern_scale.cpp
  src/known_radius_circle.cpp
  src/detector.cpp
)
target_include_directories(tandem_vision PUBLIC include)
target_link_libraries(tandem_vision PRIVATE tandem_common)
tandem_hosted(tandem_vision)
