#include "tandem/protocol/protocol_doc.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "tandem/frame.hpp"
#include "tandem/messages.hpp"
#include "tandem/messages_meta.hpp"

namespace tandem::protocol {

namespace {

std::string num(double v) {
  char buf[64];
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.10g", v);
  }
  return buf;
}

std::string scale_text(double s) {
  if (s == 1.0) return "1";
  const int bits = static_cast<int>(std::lround(-std::log2(s)));
  return "2^-" + std::to_string(bits);
}

template <typename M>
int frame_bytes_max() {
  return frame::encoded_size(msg::MsgTraits<M>::kMaxSize);
}

}  // namespace

double Budget::worst_direction_utilisation() const {
  return std::max(down_bytes_per_s, up_bytes_per_s) / capacity_bytes_per_s;
}

Budget link_budget() {
  Budget b;
  b.capacity_bytes_per_s = 115200.0 / 10.0;
  const std::string down = "proxy -> controller";
  const std::string up = "controller -> proxy";
  auto add = [&](const std::string& name, const std::string& dir, double hz, int bytes) {
    b.rows.push_back({name, dir, hz, bytes, hz * bytes});
  };
  add("NavState", down, 100, frame_bytes_max<msg::NavState>());
  add("Heartbeat", down, 1, frame_bytes_max<msg::Heartbeat>());
  add("Command", up, 50, frame_bytes_max<msg::Command>());
  add("TrajectoryStatus", up, 10, frame_bytes_max<msg::TrajectoryStatus>());
  add("Heartbeat", up, 1, frame_bytes_max<msg::Heartbeat>());
  add("Text", up, 2, frame_bytes_max<msg::Text>());
  b.down_bytes_per_s = b.up_bytes_per_s = 0;
  for (const auto& r : b.rows)
    (r.direction == down ? b.down_bytes_per_s : b.up_bytes_per_s) += r.bytes_per_s;
  b.total_bytes_per_s = b.down_bytes_per_s + b.up_bytes_per_s;
  return b;
}

std::string render_protocol_tables() {
  std::ostringstream out;
  out << "Protocol version " << static_cast<int>(msg::kProtocolVersion)
      << ". Payload sizes exclude the " << static_cast<int>(frame::encoded_size(0))
      << " bytes of framing (2 delimiters, COBS code, id, seq, CRC-16).\n\n";
  size_t n = 0;
  const meta::MessageMeta* ms = meta::messages(&n);
  out << "| id | message | payload bytes | frame bytes | purpose |\n|---|---|---|---|---|\n";
  for (size_t i = 0; i < n; ++i) {
    const auto& m = ms[i];
    const std::string size = m.min_size == m.max_size
                                 ? std::to_string(m.min_size)
                                 : std::to_string(m.min_size) + "-" + std::to_string(m.max_size);
    out << "| " << static_cast<int>(m.id) << " | " << m.name << " | " << size << " | "
        << static_cast<int>(frame::encoded_size(m.max_size)) << " | " << m.doc << " |\n";
  }
  for (size_t i = 0; i < n; ++i) {
    const auto& m = ms[i];
    out << "\n### " << m.name << " (id " << static_cast<int>(m.id) << ")\n\n" << m.doc << ".\n\n";
    out << "| offset | field | type | unit | scale | range | description "
           "|\n|---|---|---|---|---|---|---|\n";
    int offset = 0;
    for (uint8_t k = 0; k < m.field_count; ++k) {
      const auto& f = m.fields[k];
      const bool is_enum = std::string(f.unit) == "-";
      const std::string range = is_enum ? "see below" : num(f.min) + " .. " + num(f.max);
      out << "| " << offset << " | " << f.name << " | " << f.type << " | " << f.unit << " | "
          << scale_text(f.scale) << " | " << range << " | " << f.doc << " |\n";
      offset += f.size;
    }
  }
  size_t ne = 0;
  const meta::EnumMeta* es = meta::enums(&ne);
  out << "\n### Enumerations and flags\n\nValues not listed are rejected by the decoder (the whole "
         "frame is "
         "dropped and counted as a bad payload); undefined flag bits must be zero.\n";
  for (size_t i = 0; i < ne; ++i) {
    const auto& e = es[i];
    out << "\n**" << e.name << "** (" << (e.is_flags ? "flags, " : "") << e.type << "): " << e.doc
        << ".\n\n";
    out << (e.is_flags ? "| bit | flag | meaning |\n|---|---|---|\n"
                       : "| value | name | meaning |\n|---|---|---|\n");
    for (uint8_t k = 0; k < e.count; ++k) {
      out << "| " << static_cast<int>(e.values[k].value) << " | " << e.values[k].name << " | "
          << e.values[k].doc << " |\n";
    }
  }
  const Budget b = link_budget();
  out << "\n### Bandwidth budget (115200 baud 8N1 = " << num(b.capacity_bytes_per_s)
      << " bytes/s each way)\n\n";
  out << "| stream | direction | rate (Hz) | frame bytes | bytes/s |\n|---|---|---|---|---|\n";
  for (const auto& r : b.rows) {
    out << "| " << r.message << " | " << r.direction << " | " << num(r.rate_hz) << " | "
        << r.frame_bytes << " | " << num(r.bytes_per_s) << " |\n";
  }
  char line[256];
  std::snprintf(
      line, sizeof line,
      "\nproxy -> controller: %.0f bytes/s (%.1f %%); controller -> proxy: %.0f bytes/s (%.1f %%); "
      "both together, as if sharing one direction: %.0f bytes/s (%.1f %%), headroom %.1f %%.\n",
      b.down_bytes_per_s, 100 * b.down_bytes_per_s / b.capacity_bytes_per_s, b.up_bytes_per_s,
      100 * b.up_bytes_per_s / b.capacity_bytes_per_s, b.total_bytes_per_s,
      100 * b.total_utilisation(), 100 * (1 - b.total_utilisation()));
  out << line;
  return out.str();
}

std::string extract_generated_section(const std::string& document) {
  const auto a = document.find(kDocBegin);
  const auto z = document.find(kDocEnd);
  if (a == std::string::npos || z == std::string::npos || z < a) {
    throw std::runtime_error("generated-section markers not found");
  }
  const auto start = a + std::string(kDocBegin).size();
  std::string s = document.substr(start, z - start);
  // Markers sit on lines of their own.
  if (!s.empty() && s.front() == '\n') s.erase(0, 1);
  return s;
}

std::string replace_generated_section(const std::string& document, const std::string& section) {
  const auto a = document.find(kDocBegin);
  const auto z = document.find(kDocEnd);
  if (a == std::string::npos || z == std::string::npos || z < a) {
    throw std::runtime_error("generated-section markers not found");
  }
  const auto start = a + std::string(kDocBegin).size();
  return document.substr(0, start) + "\n" + section + document.substr(z);
}

}  // namespace tandem::protocol
