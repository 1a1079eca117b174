# Pictures a person looks at: a frame demosaiced, white-balanced and turned upright, with
# the detector's markers, the colour regions it did not choose and the pose drawn on it
# (cairo), written as PNG. Used by `tandem render --png`, `detect --annotate`,
# `pose --annotate`.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(tandem_annotate STATIC src/view_image.cpp src/overlay.cpp src/lut_regions.cpp)
target_include_directories(tandem_annotate PUBLIC include)
target_link_libraries(tandem_annotate PUBLIC tandem_vision tandem_geometry tandem_imageio
                                       PRIVATE PkgConfig::CAIRO)
tandem_hosted(tandem_annotate)
