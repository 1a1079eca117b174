// tandem navdump: decode AR.Drone navdata from raw packet files and pcap/pcapng captures.
// One JSON line (default) or CSV row (one column per value) per datagram; bad input, or an
// input with no datagram at all, is reported on stderr with the file name and the exit
// code is 1, but every good packet is still printed.
#include <iostream>

#include "tandem/navdump/navdump.hpp"
#include "verbs.hpp"

namespace tandem::cli {

void add_navdump(CLI::App& app, Context& ctx) {
  auto* verb = app.add_subcommand(
      "navdump", "Decode AR.Drone navdata from raw packet files and pcap/pcapng captures");
  static std::vector<std::string> files;
  static bool csv = false;
  static int port = 5554;
  verb->add_option("files", files, "Raw navdata files or captures of UDP port 5554")->required();
  verb->add_flag("--csv", csv, "CSV instead of JSON lines (one column per value)");
  verb->add_option("--port", port, "UDP source port of navdata in captures")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  verb->callback([&ctx] {
    int bad = 0;
    if (csv) std::cout << navdump::csv_header() << "\n";
    for (const auto& file : files) {
      const navdump::Source s = navdump::read_source(file, static_cast<uint16_t>(port));
      for (const auto& e : s.errors) {
        std::cerr << "tandem navdump: " << file << ": " << e << "\n";
        ++bad;
      }
      if (!s.readable) continue;
      // An input that yields nothing is a failure, not an empty success (a wrong --port,
      // or a file that is not navdata at all).
      if (s.datagrams.empty() && s.errors.empty()) {
        std::cerr << "tandem navdump: " << file << ": "
                  << (s.is_capture ? "no UDP datagrams from port " + std::to_string(port) +
                                         " (the drone's navdata port: --port)"
                                   : std::string("no navdata packets"))
                  << "\n";
        ++bad;
      }
      size_t index = 0;
      for (const auto& d : s.datagrams) {
        ardrone::NavdataPacket p;
        const auto err = ardrone::parse_navdata(d.bytes.data(), d.bytes.size(), &p);
        if (err != ardrone::NavdataError::None) {
          ++bad;
          std::cerr << "tandem navdump: " << file << ": packet " << index << " ("
                    << (s.is_capture ? "frame " + std::to_string(d.frame)
                                     : "offset " + std::to_string(d.offset))
                    << ", " << d.bytes.size() << " bytes): " << ardrone::to_string(err) << "\n";
        }
        if (csv) {
          std::cout << navdump::to_csv(file, index, d, err, p) << "\n";
        } else {
          std::cout << navdump::to_json(file, index, d, err, p).dump() << "\n";
        }
        ++index;
      }
    }
    std::cout.flush();
    ctx.exit_code = bad ? Exit::Failed : Exit::Ok;
  });
}

}  // namespace tandem::cli
