// The drone-proxy runtime's one error style. A step that cannot go on (an argument, the
// config file, the serial port, a socket) throws ProxyError with one line that names
// the thing, what went wrong and what to do: "serial /dev/ttyO3: cannot open ...: No
// such file or directory (--serial: the drone's debug port, ...)". main() prints each
// line as "drone-proxy: <line>" and exits 2; nothing runs until every setup step has
// succeeded. Trouble while running (an AT send fails, the serial port hangs up, navdata
// goes quiet) is not an error: it is logged with a time stamp and retried.
#pragma once

#include <stdexcept>
#include <string>

namespace tandem::proxy {

struct ProxyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Exit status of a ProxyError (documented in docs/drone-proxy.md).
constexpr int kProxyErrorExit = 2;

}  // namespace tandem::proxy
