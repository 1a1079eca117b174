#include "doc_subcommand.hpp"

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace tandem::cli {

void add_doc_subcommand(
    CLI::App* verb, Context& ctx, const std::string& help, std::function<std::string()> render,
    std::function<std::string(const std::string&, const std::string&)> replace) {
  auto* doc = verb->add_subcommand("doc", help);
  // CLI11 keeps a reference to the option's variable: it lives as long as the callback.
  auto write_path = std::make_shared<std::string>();
  doc->add_option("--write", *write_path,
                  "Rewrite the generated section of this Markdown file in place");
  doc->callback([&ctx, write_path, render, replace] {
    const std::string section = render();
    const std::string& path = *write_path;
    if (path.empty()) {
      std::cout << section;
      return;
    }
    std::ifstream in(path);
    if (!in) throw Failure(path + ": cannot read");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string updated;
    try {
      updated = replace(ss.str(), section);
    } catch (const std::exception& e) {
      throw Failure(path + ": " + e.what());
    }
    std::ofstream out(path);
    if (!(out << updated)) throw Failure(path + ": cannot write");
    ctx.exit_code = Exit::Ok;
  });
}

}  // namespace tandem::cli
