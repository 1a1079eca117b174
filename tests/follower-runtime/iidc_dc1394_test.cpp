// The real libdc1394 behind the IIDC seam (Dc1394Api), on a machine without an IIDC
// camera (the test hosts, and qemu-arm for the board's dynamic build): it initialises,
// enumerates an empty bus, and `iidc:` fails with the one-line "no IIDC camera" error.
#include <catch2/catch.hpp>

#include "tandem/follower/runtime/camera_uri.hpp"
#include "tandem/follower/runtime/iidc_source.hpp"

using namespace tandem::follower::runtime;

namespace {
std::string open_error(const std::string& uri) {
  try {
    open_camera(parse_camera_uri(uri), CameraRequest{}, 0);
  } catch (const CameraError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("iidc: libdc1394 is linked in, finds no camera here and says so", "[iidc]") {
  const std::unique_ptr<IidcApi> api = make_dc1394_api();
  REQUIRE(api);  // this program links tandem_follower_dc1394, not the fallback
  CHECK(api->cameras().empty());
  CHECK(api->last_error().empty());  // an empty bus is not an error
  CHECK(api->fd() == -1);            // no camera opened
  CHECK(open_error("iidc:") ==
        "camera iidc:(first camera): no IIDC camera found; check the cable and permissions "
        "(dmesg)");
  CHECK(open_error("iidc:00b09d01006f1234@30") ==
        "camera iidc:00b09d01006f1234: no IIDC camera found; check the cable and permissions "
        "(dmesg)");
}
