// drone-proxy settings: command-line values plus an optional `key = value` file
// (--config). Pure: parsing takes text and returns errors as strings.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tandem::proxy {

struct ProxyConfig {
  // NavState forwarding: at most this many frames per second (0: every packet). Above it,
  // packets are decimated (demo mode is 15 Hz, full navdata ~200 Hz).
  double rate_hz = 100;
  // Failsafe: no valid Command for this long -> hover (PCMD flag 0), then land.
  uint32_t hover_after_ms = 300;
  uint32_t land_after_ms = 2000;
  // No accepted navdata for this long -> hover with REF withheld, then REF land and no
  // take-off until a new TakeOff Command (docs/reliability.md).
  uint32_t navdata_hover_ms = 300;
  uint32_t navdata_land_ms = 1000;
  // Commanded fractions are clamped to +-these (1 = the drone's configured maximum).
  double max_roll = 1, max_pitch = 1, max_gaz = 1, max_yaw = 1;
  // Navdata: demo (15 Hz, options demo + time) or full (~200 Hz, every option).
  bool navdata_demo = true;
  // Handshake and link timing.
  uint32_t at_interval_ms = 30;       // current command re-sent this often (DG p.35)
  uint32_t navdata_timeout_ms = 500;  // no accepted packet for this long: re-handshake
  uint32_t wake_interval_ms = 200;    // wake-up datagram repeat while waiting
  uint32_t ack_timeout_ms = 500;      // CONFIG/CTRL repeated if the ACK bit does not move
  uint32_t heartbeat_interval_ms = 1000;
  // AR.Drone 2.0 multiconfig: AT*CONFIG_IDS before every CONFIG outside the common
  // category. The ids are 8 hex digits; all zeros address the default configuration.
  bool config_ids = true;
  std::string session_id = "00000000", profile_id = "00000000", application_id = "00000000";
  // Extra drone configuration sent after the navdata handshake ("control:altitude_max",
  // "3000"), in order. Empty: the drone's own settings are kept.
  std::vector<std::pair<std::string, std::string>> drone_config;
  bool verbose = false;
};

// Applies one `key = value` setting; returns an error message, or "" on success.
std::string apply_setting(ProxyConfig& c, const std::string& key, const std::string& value);
// Parses a config file's text (lines `key = value`, `#` comments, blank lines). Errors
// name the line: "line 3: unknown key 'foo'".
std::vector<std::string> parse_config_text(ProxyConfig& c, const std::string& text);
// Cross-field checks (limits in range, land after hover, ...); "" if consistent.
std::string validate(const ProxyConfig& c);
// Whether a drone config key belongs to the common category (no CONFIG_IDS needed).
bool is_common_config_key(const std::string& key);

}  // namespace tandem::proxy
