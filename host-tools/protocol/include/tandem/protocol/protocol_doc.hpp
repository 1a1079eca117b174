// Markdown tables of the message schema and the serial-link bandwidth budget, generated
// from common/include/tandem/messages.hpp. docs/protocol.md embeds this output between
// markers; a test fails when the two disagree, and `tandem protocol doc --write` fixes it.
#pragma once

#include <string>
#include <vector>

namespace tandem::protocol {

inline constexpr const char* kDocBegin = "<!-- BEGIN GENERATED: tandem protocol doc -->";
inline constexpr const char* kDocEnd = "<!-- END GENERATED: tandem protocol doc -->";

// One stream of the bandwidth budget.
struct BudgetRow {
  std::string message;
  std::string direction;  // "proxy -> controller" or "controller -> proxy"
  double rate_hz;
  int frame_bytes;  // on the wire, both delimiters included
  double bytes_per_s;
};

struct Budget {
  std::vector<BudgetRow> rows;
  double capacity_bytes_per_s;  // 115200 baud, 8N1: 10 bits per byte
  double down_bytes_per_s;      // proxy -> controller
  double up_bytes_per_s;        // controller -> proxy
  double total_bytes_per_s;     // both directions, as if they shared one direction
  double worst_direction_utilisation() const;
  double total_utilisation() const { return total_bytes_per_s / capacity_bytes_per_s; }
};

// The streams of a flying leader: NavState 100 Hz, Command 50 Hz, TrajectoryStatus
// 10 Hz, Heartbeat 1 Hz each way and Text lines at 2 Hz at their maximum length.
Budget link_budget();

// The generated section of docs/protocol.md (without the markers).
std::string render_protocol_tables();

// Replaces the generated section of a Markdown document. Throws std::runtime_error if
// the markers are missing.
std::string replace_generated_section(const std::string& document, const std::string& section);
// The generated section as it stands in a document; throws if the markers are missing.
std::string extract_generated_section(const std::string& document);

}  // namespace tandem::protocol
