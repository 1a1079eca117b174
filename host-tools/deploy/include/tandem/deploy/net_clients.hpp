// Minimal FTP and telnet clients for `tandem deploy` (numeric IPv4 only, no name
// lookups): what the drones' BusyBox ftpd and telnetd need, nothing more.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tandem::deploy {

// A connected TCP socket with a receive/send timeout. Throws std::runtime_error.
class TcpConnection {
 public:
  TcpConnection(const std::string& ipv4, uint16_t port, double timeout_s);
  ~TcpConnection();
  TcpConnection(const TcpConnection&) = delete;
  TcpConnection& operator=(const TcpConnection&) = delete;
  void send_all(const void* data, size_t n);
  void send_all(const std::string& s) { send_all(s.data(), s.size()); }
  // Returns 0 on orderly close; throws on timeout or error.
  size_t recv_some(void* buf, size_t cap);
  void shutdown_write();
  const std::string& peer() const { return peer_; }

 private:
  int fd_ = -1;
  std::string peer_;
};

// FTP: anonymous login, binary mode (an ASCII-mode upload corrupts the binary),
// passive data connections to the control connection's address.
class FtpClient {
 public:
  FtpClient(const std::string& ipv4, uint16_t port, double timeout_s = 10);
  ~FtpClient();
  // Stores `data` as `remote_name` (relative to the FTP root) and checks its size.
  void store(const std::string& remote_name, const std::vector<uint8_t>& data);
  void quit();

 private:
  struct Reply {
    int code;
    std::string text;
  };
  Reply read_reply();
  Reply command(const std::string& line);
  std::string ip_;
  double timeout_s_;
  TcpConnection ctrl_;
  std::string buffer_;
  bool closed_ = false;
};

// Telnet: refuses every option (plain NVT), runs one shell command at a time and reads
// its output up to a marker carrying the exit status. Works with echoing telnetds.
class TelnetClient {
 public:
  TelnetClient(const std::string& ipv4, uint16_t port, double timeout_s = 15);
  struct Result {
    int status = -1;
    std::string output;
  };
  Result run(const std::string& command);
  void close();

 private:
  void pump(std::string* text);
  TcpConnection conn_;
  unsigned counter_ = 0;
  std::string pending_;
};

}  // namespace tandem::deploy
