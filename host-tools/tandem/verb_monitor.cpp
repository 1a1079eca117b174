// tandem monitor: decode the frames on a serial port live (what a drone-proxy sends:
// NavState, Heartbeat, Text), one line each, with the link error counters.
#include <chrono>
#include <csignal>
#include <iomanip>
#include <iostream>

#include "tandem/link.hpp"
#include "tandem/serial/message_text.hpp"
#include "tandem/serial/serial_port.hpp"
#include "verbs.hpp"

namespace tandem::cli {

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

std::string counters(const Receiver& r) {
  const auto& f = r.frame_stats();
  const auto& l = r.stats();
  std::ostringstream o;
  o << "frames " << f.frames_ok << " ok, errors " << r.errors() << " (crc " << f.crc_error
    << ", cobs " << f.cobs_error << ", too_long " << f.too_long << ", too_short " << f.too_short
    << ", unknown_id " << l.unknown_id << ", bad_payload " << l.bad_payload << "), seq_gaps "
    << l.seq_gaps << ", bytes " << f.bytes;
  return o.str();
}
}  // namespace

void add_monitor(CLI::App& app, Context& ctx) {
  auto* verb = app.add_subcommand(
      "monitor", "Decode protocol frames from a serial port live, one line each (libserialport)");
  static std::string device;
  static int baud = 115200;
  static long count = 0;
  static double duration = 0, stats_every = 5;
  verb->add_option("--serial", device, "Serial device")->required();
  verb->add_option("--baud", baud, "Baud rate")->capture_default_str();
  verb->add_option("--count", count, "Stop after this many messages (0: never)")
      ->capture_default_str();
  verb->add_option("--duration", duration, "Stop after this many seconds (0: never)")
      ->capture_default_str();
  verb->add_option("--stats-every", stats_every, "Print the error counters every N seconds")
      ->capture_default_str();
  verb->callback([&ctx] {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    Receiver rx;
    long messages = 0;
    try {
      serial::SerialPort port(device, baud);
      const auto start = std::chrono::steady_clock::now();
      auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      };
      double next_stats = stats_every;
      uint8_t buf[256];
      while (!g_stop && (count == 0 || messages < count) &&
             (duration == 0 || elapsed() < duration)) {
        const size_t n = port.read_some(buf, sizeof buf, 100);
        for (size_t i = 0; i < n && (count == 0 || messages < count); ++i) {
          if (!rx.push(buf[i])) continue;
          ++messages;
          std::cout << std::fixed << std::setprecision(3) << elapsed() << " seq=" << +rx.seq()
                    << " " << serial::message_text(rx.id(), rx.payload(), rx.payload_len()) << "\n";
        }
        std::cout.flush();
        if (stats_every > 0 && elapsed() >= next_stats) {
          std::cout << "# " << counters(rx) << std::endl;
          next_stats += stats_every;
        }
      }
    } catch (const std::runtime_error& e) {
      throw Failure(e.what(), Exit::Failed);
    }
    std::cout << "# " << counters(rx) << std::endl;
    ctx.exit_code = Exit::Ok;
  });
}

}  // namespace tandem::cli
