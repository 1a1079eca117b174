// The leader's parameter table as Markdown, from the table in code (params.hpp); the
// generated section of docs/firmware.md (`tandem param doc --write docs/firmware.md`).
#pragma once

#include <string>

namespace tandem::leader_tools {

inline constexpr const char* kParamDocBegin = "<!-- BEGIN GENERATED: tandem param doc -->";
inline constexpr const char* kParamDocEnd = "<!-- END GENERATED: tandem param doc -->";

std::string render_param_table();

// The text between the markers (throws std::runtime_error without them).
std::string extract_param_section(const std::string& document);
std::string replace_param_section(const std::string& document, const std::string& section);

}  // namespace tandem::leader_tools
