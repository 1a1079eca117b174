#include "tandem/leader_tools/param_doc.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "tandem/leader/param_info.hpp"

namespace tandem::leader_tools {

std::string render_param_table() {
  std::ostringstream out;
  out << "Layout version " << static_cast<int>(leader::kParamLayoutVersion) << ", "
      << static_cast<int>(leader::kParamCount) << " parameters, table CRC 0x" << std::hex
      << std::setw(4) << std::setfill('0') << leader::kParamTableCrc << std::dec
      << std::setfill(' ') << ". Values are int16; the unit is part of the name.\n\n";
  out << "| # | name | unit | default | min | max | meaning |\n";
  out << "|---:|---|---|---:|---:|---:|---|\n";
  for (uint8_t i = 0; i < leader::kParamCount; ++i) {
    const leader::ParamInfo& p = leader::param_info(i);
    std::string doc = p.doc;
    for (char& c : doc)
      if (c == '|') c = '/';
    out << "| " << static_cast<int>(i) << " | `" << p.name << "` | " << p.unit << " | "
        << p.default_value << " | " << p.min << " | " << p.max << " | " << doc << " |\n";
  }
  return out.str();
}

namespace {
void find_markers(const std::string& d, size_t* start, size_t* end) {
  const auto a = d.find(kParamDocBegin);
  const auto z = d.find(kParamDocEnd);
  if (a == std::string::npos || z == std::string::npos || z < a)
    throw std::runtime_error("generated-section markers (tandem param doc) not found");
  *start = a + std::string(kParamDocBegin).size();
  *end = z;
}
}  // namespace

std::string extract_param_section(const std::string& document) {
  size_t a = 0, z = 0;
  find_markers(document, &a, &z);
  std::string s = document.substr(a, z - a);
  if (!s.empty() && s.front() == '\n') s.erase(0, 1);
  return s;
}

std::string replace_param_section(const std::string& document, const std::string& section) {
  size_t a = 0, z = 0;
  find_markers(document, &a, &z);
  return document.substr(0, a) + "\n" + section + document.substr(z);
}

}  // namespace tandem::leader_tools
