// tandem protocol: the message schema as documentation, and the serial-link budget.
#include <iostream>

#include "doc_subcommand.hpp"
#include "tandem/protocol/protocol_doc.hpp"
#include "verbs.hpp"

namespace tandem::cli {

void add_protocol(CLI::App& app, Context& ctx) {
  auto* verb = app.add_subcommand("protocol", "Show the serial protocol schema and link budget");
  verb->require_subcommand(1);

  add_doc_subcommand(verb, ctx, "Print the generated Markdown tables of docs/protocol.md",
                     protocol::render_protocol_tables, protocol::replace_generated_section);

  auto* budget = verb->add_subcommand(
      "budget", "Print the 115200-baud link budget from the real encoded sizes");
  budget->callback([] {
    const auto b = protocol::link_budget();
    for (const auto& r : b.rows) {
      std::cout << r.message << " (" << r.direction << "): " << r.rate_hz << " Hz x "
                << r.frame_bytes << " B = " << r.bytes_per_s << " B/s\n";
    }
    std::cout << "capacity " << b.capacity_bytes_per_s << " B/s per direction; worst direction "
              << 100 * b.worst_direction_utilisation() << " %; both directions together "
              << 100 * b.total_utilisation() << " %\n";
  });
}

}  // namespace tandem::cli
