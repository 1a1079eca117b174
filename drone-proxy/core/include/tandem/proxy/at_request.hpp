// A one-shot AT command queued by a proxy component (handshake, watchdog, flat trim),
// sent in the next AT datagram ahead of the periodic REF + PCMD.
#pragma once

#include <string>

namespace tandem::proxy {

struct AtRequest {
  enum class Kind { Config, Ctrl, Ftrim, Comwdg };
  Kind kind = Kind::Comwdg;
  std::string key, value;  // Config
  bool with_ids = false;   // Config: precede with AT*CONFIG_IDS
  int mode = 0, arg = 0;   // Ctrl
};

}  // namespace tandem::proxy
