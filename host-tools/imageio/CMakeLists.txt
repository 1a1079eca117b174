# Image files for the host tools: PGM P5 (raw Bayer), PNG (libpng), raw YUYV; demosaic
# for viewing; one loader that turns any of them into a detector frame.
add_library(tandem_imageio STATIC src/file_bytes.cpp src/pgm.cpp src/png.cpp src/raw.cpp src/convert.cpp src/frame_file.cpp)
target_include_directories(tandem_imageio PUBLIC include)
target_link_libraries(tandem_imageio PUBLIC tandem_vision PRIVATE PNG::PNG)
tandem_hosted(tandem_imageio)
