// tandem monitor: decode the frames on a serial port live (what a drone-proxy sends:
// NavState, Heartbeat, Text), one line each, with the link error counters. Text lines by
// default; --json (one object per message) or --csv (one message type, one column per
// field) for programs, with the comments (# ...) on stderr then. Bytes that were already
// waiting when the port opened are discarded and reported, never decoded as live data.
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "serial_options.hpp"
#include "tandem/link.hpp"
#include "tandem/serial/message_text.hpp"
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

enum class Format { Text, Json, Csv };

struct MonitorOptions {
  PortOptions port;
  long count = 0;
  double duration = 0, stats_every = 5;
  bool json = false, csv = false;
  std::string message;  // only this message type ("" = all; --csv: NavState)
};

std::string csv_cell(const serial::FieldText& f) {
  if (f.kind != serial::FieldKind::Text && f.value.find_first_of(",\"") == std::string::npos)
    return f.value;
  std::string q = "\"";
  for (char c : f.value)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// One decoded message in the chosen format.
std::string format_message(Format format, double t_s, uint8_t seq, const Receiver& rx) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(3) << t_s;
  if (format == Format::Text)
    return o.str() + " seq=" + std::to_string(seq) + " " +
           serial::message_text(rx.id(), rx.payload(), rx.payload_len());
  serial::MessageFields m;
  if (!serial::message_fields(rx.id(), rx.payload(), rx.payload_len(), &m)) return "";
  if (format == Format::Csv) {
    std::string row = o.str() + "," + std::to_string(seq);
    for (const auto& f : m.fields)
      row += "," + csv_cell(f);
    return row;
  }
  nlohmann::ordered_json fields;
  for (const auto& f : m.fields)
    fields[f.name] = f.kind == serial::FieldKind::Number ? nlohmann::ordered_json::parse(f.value)
                                                         : nlohmann::ordered_json(f.value);
  nlohmann::ordered_json j;
  j["t_s"] = nlohmann::ordered_json::parse(o.str());
  j["seq"] = seq;
  j["msg"] = m.name;
  j["fields"] = fields;
  return j.dump();
}

uint8_t resolve_message(const std::string& name) {
  uint8_t id = 0;
  if (!serial::message_id(name, &id))
    throw Failure("--message '" + name + "' is not a message (" + serial::message_names() + ")",
                  Exit::Usage);
  return id;
}

void monitor(const MonitorOptions& o) {
  if (o.json && o.csv) throw Failure("--json and --csv exclude each other", Exit::Usage);
  const Format format = o.json ? Format::Json : o.csv ? Format::Csv : Format::Text;
  const std::string only = o.message.empty() && o.csv ? "NavState" : o.message;
  const int only_id = only.empty() ? -1 : resolve_message(only);
  // Comments go where they do not break the data: stdout for text, stderr otherwise.
  std::ostream& notes = format == Format::Text ? std::cout : std::cerr;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  posix::SerialPort port = open_port(o.port);
  notes << "# " << port.path() << " at " << o.port.baud << " baud: " << port.stale_bytes()
        << " stale bytes discarded on open" << std::endl;
  if (format == Format::Csv) {
    std::cout << "t_s,seq";
    for (const auto& f : serial::field_names(static_cast<uint8_t>(only_id)))
      std::cout << "," << f;
    std::cout << std::endl;
  }
  Receiver rx;
  long messages = 0;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  double next_stats = o.stats_every;
  uint8_t buf[256];
  try {
    while (!g_stop && (o.count == 0 || messages < o.count) &&
           (o.duration == 0 || elapsed() < o.duration)) {
      const size_t n = port.read_some(buf, sizeof buf, 100);
      for (size_t i = 0; i < n && (o.count == 0 || messages < o.count); ++i) {
        if (!rx.push(buf[i]) || (only_id >= 0 && rx.id() != only_id)) continue;
        ++messages;
        std::cout << format_message(format, elapsed(), rx.seq(), rx) << "\n";
      }
      std::cout.flush();
      if (o.stats_every > 0 && elapsed() >= next_stats) {
        notes << "# " << counters(rx) << std::endl;
        next_stats += o.stats_every;
      }
    }
  } catch (const posix::SerialError& e) {
    throw Failure(e.what(), Exit::Failed);
  }
  notes << "# " << counters(rx) << std::endl;
}
}  // namespace

void add_monitor(CLI::App& app, Context& ctx) {
  auto* verb = app.add_subcommand(
      "monitor", "Decode protocol frames from a serial port live, one line each (text/JSON/CSV)");
  static MonitorOptions o;
  add_port_options(verb, o.port, "the drone-proxy's serial port (a USB-serial adapter)");
  verb->add_option("--count", o.count, "Stop after this many messages (0: never)")
      ->capture_default_str();
  verb->add_option("--duration", o.duration, "Stop after this many seconds (0: never)")
      ->capture_default_str();
  verb->add_option("--stats-every", o.stats_every, "Print the error counters every N seconds")
      ->capture_default_str();
  verb->add_flag("--json", o.json, "One JSON object per message (comments on stderr)");
  verb->add_flag("--csv", o.csv,
                 "CSV of one message type (--message, default NavState), one column per field");
  verb->add_option("--message", o.message, "Only this message (NavState, Heartbeat, Text, ...)");
  verb->callback([&ctx] {
    monitor(o);
    ctx.exit_code = Exit::Ok;
  });
}

}  // namespace tandem::cli
