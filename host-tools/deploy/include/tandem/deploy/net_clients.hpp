// FTP upload and telnet shell sessions for `tandem deploy`, on libcurl (numeric IPv4
// only, no name lookups): what the drones' BusyBox ftpd and telnetd need.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

typedef void CURL;

namespace tandem::deploy {

// FTP: anonymous login, binary mode (an ASCII-mode upload corrupts the binary), passive
// data connections to the control connection's address, one control connection for
// every file. Throws std::runtime_error naming the server and the file.
class FtpClient {
 public:
  FtpClient(const std::string& ipv4, uint16_t port, double timeout_s = 10);
  ~FtpClient();
  FtpClient(const FtpClient&) = delete;
  FtpClient& operator=(const FtpClient&) = delete;
  // Stores `data` as `remote_name` (relative to the FTP root) and checks its size there.
  void store(const std::string& remote_name, const std::vector<uint8_t>& data);
  void quit();

 private:
  void perform(const std::string& what);
  CURL* curl_ = nullptr;
  std::string peer_, base_url_;
  char error_[256] = {};
};

// Telnet: one shell session per call of session(); each command's output is read up
// to a marker carrying its exit status (libcurl answers the option negotiation).
class TelnetClient {
 public:
  struct Result {
    int status = -1;
    std::string output;
  };
  // Gets the previous command's result (nullptr at first) and returns the next command,
  // or nothing to end the session.
  using Next = std::function<std::optional<std::string>(const Result* last)>;

  TelnetClient(const std::string& ipv4, uint16_t port, double timeout_s = 15);
  // Runs commands until `next` returns nothing; throws std::runtime_error when the
  // server cannot be reached, closes early or a command does not finish in time.
  void session(const Next& next);
  // One command in a session of its own.
  Result run(const std::string& command);

 private:
  std::string ip_;
  uint16_t port_;
  double timeout_s_;
};

}  // namespace tandem::deploy
