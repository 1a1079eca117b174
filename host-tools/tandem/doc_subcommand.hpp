// `tandem <verb> doc [--write FILE.md]`: print a generated Markdown section, or splice it
// into a document in place (docs/protocol.md, docs/firmware.md), shared by the verbs
// whose documentation is generated from the code so that it cannot drift.
#pragma once

#include <functional>
#include <string>

#include "verbs.hpp"

namespace tandem::cli {

// `render` gives the section; `replace(document, section)` returns the document with its
// generated section replaced, throwing std::exception if the markers are missing.
void add_doc_subcommand(CLI::App* verb, Context& ctx, const std::string& help,
                        std::function<std::string()> render,
                        std::function<std::string(const std::string&, const std::string&)> replace);

}  // namespace tandem::cli
