#include "tandem/serial/uart_text.hpp"

#include <cstdint>
#include <cstdio>

#include "tandem/frame.hpp"
#include "tandem/serial/message_text.hpp"

namespace tandem::serial {

namespace {

bool is_text(unsigned char c) {
  return (c >= 0x20 && c <= 0x7E) || c == '\t' || c == '\r' || c == '\n';
}

bool all_text(const std::string& s) {
  for (unsigned char c : s)
    if (!is_text(c)) return false;
  return true;
}

std::string hex_line(const std::string& s, const char* what) {
  std::string line = std::string("[") + what + ", " + std::to_string(s.size()) + " bytes]";
  char b[4];
  for (unsigned char c : s) {
    std::snprintf(b, sizeof b, " %02x", c);
    line += b;
  }
  return line + "\n";
}

// The segment between two delimiters as one frame line, or "" if it is no valid frame.
std::string frame_line(const std::string& segment, FrameView view) {
  frame::Decoder d;
  d.push(0);
  for (unsigned char c : segment)
    d.push(c);
  if (!d.push(0)) return "";
  if (view == FrameView::Hex) return hex_line(segment, "frame");
  return "[frame seq " + std::to_string(d.seq()) + "] " +
         message_text(d.id(), d.payload(), d.payload_len()) + "\n";
}

}  // namespace

std::string uart_text(const std::string& bytes, FrameView view) {
  std::string out;
  size_t start = 0;
  while (start <= bytes.size()) {
    size_t end = bytes.find('\0', start);
    const bool delimited = end != std::string::npos;
    if (!delimited) end = bytes.size();
    const std::string segment = bytes.substr(start, end - start);
    // A frame needs a delimiter on both sides: the one before it ended the last segment.
    const std::string frame = delimited && start > 0 ? frame_line(segment, view) : "";
    if (!frame.empty() || !all_text(segment)) {
      if (!out.empty() && out.back() != '\n') out += '\n';
      out += frame.empty() ? hex_line(segment, "binary") : frame;
    } else {
      out += segment;
    }
    start = end + 1;
  }
  return out;
}

}  // namespace tandem::serial
