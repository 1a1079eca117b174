// libFuzzer target: the image readers (PGM, PNG) and the frame loader over them.
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "fuzz_file.hpp"
#include "tandem/imageio/frame_file.hpp"
#include "tandem/imageio/image_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace io = tandem::imageio;
  const std::string ext = size > 0 && data[0] == 0x89 ? "png" : "pgm";
  const std::string path = tandem::fuzz::input_file(data, size, ext.c_str());
  try {
    (void)(ext == "png" ? io::read_png(path) : io::read_pgm(path));
  } catch (const io::ImageError&) {
  }
  try {
    io::FrameOptions o;
    (void)io::load_frame(path, o);
  } catch (const io::ImageError&) {
  }
  std::remove(path.c_str());
  return 0;
}
