// tandem protocol: the message schema as documentation, and the serial-link budget.
#include <fstream>
#include <iostream>
#include <sstream>

#include "tandem/protocol/protocol_doc.hpp"
#include "verbs.hpp"

namespace tandem::cli {

void add_protocol(CLI::App& app, Context& ctx) {
  auto* verb = app.add_subcommand("protocol", "Show the serial protocol schema and link budget");
  verb->require_subcommand(1);

  auto* doc =
      verb->add_subcommand("doc", "Print the generated Markdown tables of docs/protocol.md");
  static std::string write_path;
  doc->add_option("--write", write_path,
                  "Rewrite the generated section of this Markdown file in place");
  doc->callback([&ctx] {
    const std::string tables = protocol::render_protocol_tables();
    if (write_path.empty()) {
      std::cout << tables;
      return;
    }
    std::ifstream in(write_path);
    if (!in) throw Failure(write_path + ": cannot read");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string updated;
    try {
      updated = protocol::replace_generated_section(ss.str(), tables);
    } catch (const std::exception& e) {
      throw Failure(write_path + ": " + e.what());
    }
    std::ofstream out(write_path);
    if (!(out << updated)) throw Failure(write_path + ": cannot write");
    ctx.exit_code = 0;
  });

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
