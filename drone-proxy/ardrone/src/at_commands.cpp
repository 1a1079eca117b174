#include "tandem/ardrone/at_commands.hpp"

#include <bit>
#include <charconv>
#include <cstdio>

namespace tandem::ardrone {

int32_t at_float(float v) {
  return std::bit_cast<int32_t>(v);
}
float at_float_value(int32_t bits) {
  return std::bit_cast<float>(bits);
}

bool AtBatch::add(const char* name, std::string_view body) {
  char head[48];
  const int n =
      std::snprintf(head, sizeof head, "AT*%s=%lu", name, static_cast<unsigned long>(*seq_));
  if (n <= 0) return false;
  const size_t len = static_cast<size_t>(n) + body.size() + 1;
  if (text_.size() + len > kAtDatagramMax) return false;
  text_.append(head, static_cast<size_t>(n));
  text_.append(body);
  text_.push_back('\r');
  ++*seq_;
  ++count_;
  return true;
}

bool AtBatch::ref(uint32_t bits) {
  char b[24];
  const int n = std::snprintf(b, sizeof b, ",%ld", static_cast<long>(static_cast<int32_t>(bits)));
  return add("REF", std::string_view(b, static_cast<size_t>(n)));
}

bool AtBatch::pcmd(int flag, float roll, float pitch, float gaz, float yaw) {
  char b[80];
  const int n = std::snprintf(b, sizeof b, ",%d,%ld,%ld,%ld,%ld", flag,
                              static_cast<long>(at_float(roll)), static_cast<long>(at_float(pitch)),
                              static_cast<long>(at_float(gaz)), static_cast<long>(at_float(yaw)));
  return add("PCMD", std::string_view(b, static_cast<size_t>(n)));
}

bool AtBatch::ftrim() {
  return add("FTRIM", {});
}
bool AtBatch::comwdg() {
  return add("COMWDG", {});
}

bool AtBatch::ctrl(int mode, int arg) {
  char b[32];
  const int n = std::snprintf(b, sizeof b, ",%d,%d", mode, arg);
  return add("CTRL", std::string_view(b, static_cast<size_t>(n)));
}

namespace {
bool quotable(std::string_view s) {
  for (char c : s)
    if (c == '"' || c == '\r' || c == '\n') return false;
  return true;
}
}  // namespace

bool AtBatch::config(std::string_view key, std::string_view value) {
  if (!quotable(key) || !quotable(value)) return false;
  std::string body;
  body.reserve(key.size() + value.size() + 6);
  body += ",\"";
  body += key;
  body += "\",\"";
  body += value;
  body += '"';
  return add("CONFIG", body);
}

bool AtBatch::config_ids(std::string_view session, std::string_view profile, std::string_view app) {
  if (!quotable(session) || !quotable(profile) || !quotable(app)) return false;
  std::string body;
  for (std::string_view s : {session, profile, app}) {
    body += ",\"";
    body += s;
    body += '"';
  }
  return add("CONFIG_IDS", body);
}

namespace {
// Parses one command (without its CR). Returns false if malformed.
bool parse_one(std::string_view s, AtCommand* out) {
  if (s.size() < 4 || s.substr(0, 3) != "AT*") return false;
  const size_t eq = s.find('=');
  if (eq == std::string_view::npos || eq == 3) return false;
  out->name = std::string(s.substr(3, eq - 3));
  size_t p = eq + 1;
  bool first = true;
  while (true) {
    AtArg arg;
    if (p < s.size() && s[p] == '"') {
      const size_t close = s.find('"', p + 1);
      if (close == std::string_view::npos) return false;
      arg.is_string = true;
      arg.text = std::string(s.substr(p + 1, close - p - 1));
      p = close + 1;
    } else {
      size_t end = s.find(',', p);
      if (end == std::string_view::npos) end = s.size();
      const std::string_view num = s.substr(p, end - p);
      if (num.empty()) return false;
      const auto r = std::from_chars(num.data(), num.data() + num.size(), arg.number);
      if (r.ec != std::errc() || r.ptr != num.data() + num.size()) return false;
      p = end;
    }
    if (first) {
      if (arg.is_string || arg.number < 0 || arg.number > 0xFFFFFFFFLL) return false;
      out->seq = static_cast<uint32_t>(arg.number);
      first = false;
    } else {
      out->args.push_back(std::move(arg));
    }
    if (p >= s.size()) return true;
    if (s[p] != ',') return false;
    ++p;
  }
}
}  // namespace

std::vector<AtCommand> parse_at_datagram(std::string_view d, size_t* errors) {
  std::vector<AtCommand> out;
  size_t start = 0;
  while (start < d.size()) {
    const size_t cr = d.find('\r', start);
    if (cr == std::string_view::npos) {
      if (errors) ++*errors;  // unterminated last command
      break;
    }
    std::string_view one = d.substr(start, cr - start);
    // Tolerate LF line ends from hand-typed clients.
    while (!one.empty() && one.front() == '\n')
      one.remove_prefix(1);
    if (!one.empty()) {
      AtCommand c;
      if (parse_one(one, &c)) {
        out.push_back(std::move(c));
      } else if (errors) {
        ++*errors;
      }
    }
    start = cr + 1;
  }
  return out;
}

}  // namespace tandem::ardrone
