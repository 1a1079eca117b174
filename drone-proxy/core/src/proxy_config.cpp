#include "tandem/proxy/proxy_config.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace tandem::proxy {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool to_double(const std::string& v, double* out) {
  if (v.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(v.c_str(), &end);
  if (errno != 0 || end != v.c_str() + v.size() || !std::isfinite(d)) return false;
  *out = d;
  return true;
}

bool to_u32(const std::string& v, uint32_t* out) {
  if (v.empty() || v[0] == '-') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long n = std::strtoull(v.c_str(), &end, 10);
  if (errno != 0 || end != v.c_str() + v.size() || n > 0xFFFFFFFFull) return false;
  *out = static_cast<uint32_t>(n);
  return true;
}

bool to_bool(const std::string& v, bool* out) {
  if (v == "1" || v == "true" || v == "on" || v == "yes") {
    *out = true;
    return true;
  }
  if (v == "0" || v == "false" || v == "off" || v == "no") {
    *out = false;
    return true;
  }
  return false;
}

bool hex8(const std::string& v) {
  if (v.size() != 8) return false;
  for (char ch : v)
    if (!((ch >= '0' && ch <= '9') || (ch >= 'a' && ch <= 'f') || (ch >= 'A' && ch <= 'F')))
      return false;
  return true;
}
}  // namespace

std::string apply_setting(ProxyConfig& c, const std::string& key, const std::string& value) {
  const std::string bad = "bad value '" + value + "' for " + key;
  auto dbl = [&](double* field) { return to_double(value, field) ? "" : bad; };
  auto u32 = [&](uint32_t* field) { return to_u32(value, field) ? "" : bad; };
  if (key == "rate") return dbl(&c.rate_hz);
  if (key == "hover_after_ms") return u32(&c.hover_after_ms);
  if (key == "land_after_ms") return u32(&c.land_after_ms);
  if (key == "navdata_hover_ms") return u32(&c.navdata_hover_ms);
  if (key == "navdata_land_ms") return u32(&c.navdata_land_ms);
  if (key == "max_roll") return dbl(&c.max_roll);
  if (key == "max_pitch") return dbl(&c.max_pitch);
  if (key == "max_gaz") return dbl(&c.max_gaz);
  if (key == "max_yaw") return dbl(&c.max_yaw);
  if (key == "at_interval_ms") return u32(&c.at_interval_ms);
  if (key == "navdata_timeout_ms") return u32(&c.navdata_timeout_ms);
  if (key == "wake_interval_ms") return u32(&c.wake_interval_ms);
  if (key == "ack_timeout_ms") return u32(&c.ack_timeout_ms);
  if (key == "heartbeat_interval_ms") return u32(&c.heartbeat_interval_ms);
  if (key == "navdata") {
    if (value == "demo")
      c.navdata_demo = true;
    else if (value == "full")
      c.navdata_demo = false;
    else
      return bad + " (demo or full)";
    return "";
  }
  if (key == "config_ids") return to_bool(value, &c.config_ids) ? "" : bad;
  if (key == "verbose") return to_bool(value, &c.verbose) ? "" : bad;
  if (key == "session_id" || key == "profile_id" || key == "application_id") {
    if (!hex8(value)) return bad + " (8 hex digits)";
    (key == "session_id"   ? c.session_id
     : key == "profile_id" ? c.profile_id
                           : c.application_id) = value;
    return "";
  }
  if (key.rfind("drone.", 0) == 0) {
    const std::string k = key.substr(6);
    if (k.find(':') == std::string::npos || k.find('"') != std::string::npos ||
        value.find('"') != std::string::npos)
      return "bad drone setting '" + key + "' (drone.section:name = value, no quotes)";
    c.drone_config.emplace_back(k, value);
    return "";
  }
  return "unknown key '" + key + "'";
}

std::vector<std::string> parse_config_text(ProxyConfig& c, const std::string& text) {
  std::vector<std::string> errors;
  size_t start = 0, line_no = 0;
  while (start <= text.size()) {
    size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    ++line_no;
    std::string line = text.substr(start, nl - start);
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    line = trim(line);
    if (!line.empty()) {
      const auto eq = line.find('=');
      if (eq == std::string::npos) {
        errors.push_back("line " + std::to_string(line_no) + ": expected key = value");
      } else {
        const std::string err =
            apply_setting(c, trim(line.substr(0, eq)), trim(line.substr(eq + 1)));
        if (!err.empty()) errors.push_back("line " + std::to_string(line_no) + ": " + err);
      }
    }
    start = nl + 1;
  }
  return errors;
}

std::string validate(const ProxyConfig& c) {
  if (c.rate_hz < 0 || c.rate_hz > 1000) return "rate must be in [0, 1000] Hz (0: every packet)";
  for (double m : {c.max_roll, c.max_pitch, c.max_gaz, c.max_yaw})
    if (m < 0 || m > 1) return "max_roll/max_pitch/max_gaz/max_yaw must be in [0, 1]";
  if (c.hover_after_ms == 0 || c.land_after_ms <= c.hover_after_ms)
    return "need 0 < hover_after_ms < land_after_ms";
  if (c.navdata_hover_ms == 0 || c.navdata_land_ms <= c.navdata_hover_ms)
    return "need 0 < navdata_hover_ms < navdata_land_ms";
  if (c.at_interval_ms == 0 || c.at_interval_ms > 1000) return "at_interval_ms must be 1..1000";
  if (c.navdata_timeout_ms < 50 || c.wake_interval_ms < 10 || c.ack_timeout_ms < 10)
    return "navdata_timeout_ms >= 50, wake_interval_ms >= 10, ack_timeout_ms >= 10";
  if (c.heartbeat_interval_ms == 0) return "heartbeat_interval_ms must be positive";
  return "";
}

bool is_common_config_key(const std::string& key) {
  // The common category of the SDK's config_keys.h: general:*, network:*, pic:*, gps:*
  // ; control:*, video:*, detect:*, leds:*, userbox:* are per-user/
  // application/session on the 2.0 and need AT*CONFIG_IDS first.
  for (const char* p : {"general:", "network:", "pic:", "gps:"})
    if (key.rfind(p, 0) == 0) return true;
  return false;
}

}  // namespace tandem::proxy
