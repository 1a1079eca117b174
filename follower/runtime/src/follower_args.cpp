#include "tandem/follower/runtime/follower_args.hpp"

#include <cctype>
#include <cstdlib>

#include "tandem/follower/runtime/serial_link.hpp"

namespace tandem::follower::runtime {

const char* const kFollowerUsage =
    "usage: follower --camera URI --serial DEV --config follower.yaml --log run.csv [options]\n"
    "  --camera URI        v4l2:/dev/videoN[@RATE][?format=BGGR|GRBG|RGGB|GBRG|YUYV]\n"
    "                      iidc:[GUID][@RATE]   replay:DIR[@RATE]   sim:SOCKET_PATH\n"
    "  --serial DEV        the drone-proxy's serial port (AR.Drone 2.0: /dev/ttyO3)\n"
    "  --config FILE       follower.yaml (keys and units: docs/follower.md)\n"
    "  --log FILE          CSV log, one row per frame (header with units)\n"
    "  --camera-info FILE  camera calibration YAML (default: the reference camera)\n"
    "  --pattern FILE      marker pattern YAML     --mount FILE  camera mount YAML\n"
    "  --baud N            serial baud rate (115200)\n"
    "  --start             take off at once (as `start` on stdin)\n"
    "  --exit-after-landing  exit once the drone has landed, whatever landed it\n"
    "  --verbose           statistics every 10 s\n"
    "Operator input on stdin: start | land | quit.  SIGINT/SIGTERM: land, then exit.\n"
    "Once stdin is closed (e.g. < /dev/null), the follower exits after the next landing.\n"
    "Exit status: 0 done, 1 runtime failure, 2 usage or configuration error.\n";

std::string parse_follower_args(int argc, const char* const* argv, FollowerArgs* a) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&](std::string* v) -> std::string {
      if (i + 1 >= argc) return k + " needs a value";
      *v = argv[++i];
      return v->empty() ? k + " needs a non-empty value" : "";
    };
    std::string err;
    if (k == "--help" || k == "-h") {
      a->help = true;
    } else if (k == "--camera") {
      err = value(&a->camera);
    } else if (k == "--serial") {
      err = value(&a->serial);
    } else if (k == "--config") {
      err = value(&a->config);
    } else if (k == "--log") {
      err = value(&a->log);
    } else if (k == "--camera-info") {
      err = value(&a->camera_info);
    } else if (k == "--pattern") {
      err = value(&a->pattern);
    } else if (k == "--mount") {
      err = value(&a->mount);
    } else if (k == "--baud") {
      std::string b;
      err = value(&b);
      char* end = nullptr;
      const unsigned long v = std::strtoul(b.c_str(), &end, 10);
      if (err.empty() && (*end != '\0' || !supported_baud(uint32_t(v))))
        err = "unsupported --baud " + b + " (use 115200)";
      a->baud = uint32_t(v);
    } else if (k == "--start") {
      a->start = true;
    } else if (k == "--exit-after-landing") {
      a->exit_after_landing = true;
    } else if (k == "--verbose") {
      a->verbose = true;
    } else {
      err = "unknown option '" + k + "'";
    }
    if (!err.empty()) return err;
  }
  if (a->help) return "";
  for (auto [v, name] : {std::pair{&a->camera, "--camera URI"},
                         {&a->serial, "--serial DEV"},
                         {&a->config, "--config FILE"},
                         {&a->log, "--log FILE"}}) {
    if (v->empty()) return std::string(name) + " is required";
  }
  return "";
}

OperatorLine parse_operator_line(const std::string& line) {
  std::string w;
  for (char c : line)
    if (!std::isspace(static_cast<unsigned char>(c)))
      w += char(std::tolower(static_cast<unsigned char>(c)));
  if (w.empty()) return OperatorLine::Empty;
  if (w == "start" || w == "s" || w == "takeoff") return OperatorLine::Start;
  if (w == "land" || w == "l") return OperatorLine::Land;
  if (w == "quit" || w == "q" || w == "exit") return OperatorLine::Quit;
  return OperatorLine::Unknown;
}

}  // namespace tandem::follower::runtime
