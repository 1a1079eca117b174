#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "tandem/deploy/net_clients.hpp"

namespace tandem::deploy {

namespace {
[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what);
}
}  // namespace

TcpConnection::TcpConnection(const std::string& ipv4, uint16_t port, double timeout_s)
    : peer_(ipv4 + ":" + std::to_string(port)) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (::inet_pton(AF_INET, ipv4.c_str(), &a.sin_addr) != 1)
    fail("'" + ipv4 + "' is not a numeric IPv4 address");
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail(std::string("socket: ") + std::strerror(errno));
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(timeout_s);
  tv.tv_usec = static_cast<suseconds_t>((timeout_s - static_cast<double>(tv.tv_sec)) * 1e6);
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    fail("cannot connect to " + peer_ + ": " + why);
  }
}

TcpConnection::~TcpConnection() {
  if (fd_ >= 0) ::close(fd_);
}

void TcpConnection::send_all(const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::send(fd_, p, n, MSG_NOSIGNAL);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("send to " + peer_ + ": " + std::strerror(errno));
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
}

size_t TcpConnection::recv_some(void* buf, size_t cap) {
  while (true) {
    const ssize_t r = ::recv(fd_, buf, cap, 0);
    if (r >= 0) return static_cast<size_t>(r);
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) fail("timed out waiting for " + peer_);
    fail("receive from " + peer_ + ": " + std::strerror(errno));
  }
}

void TcpConnection::shutdown_write() {
  ::shutdown(fd_, SHUT_WR);
}

// ---- FTP ----------------------------------------------------------------------------------------

FtpClient::FtpClient(const std::string& ipv4, uint16_t port, double timeout_s)
    : ip_(ipv4), timeout_s_(timeout_s), ctrl_(ipv4, port, timeout_s) {
  Reply r = read_reply();
  if (r.code != 220) fail("FTP " + ctrl_.peer() + ": unexpected greeting: " + r.text);
  r = command("USER anonymous");
  if (r.code == 331) r = command("PASS tandem@");
  if (r.code != 230) fail("FTP " + ctrl_.peer() + ": anonymous login refused: " + r.text);
  r = command("TYPE I");
  if (r.code != 200) fail("FTP " + ctrl_.peer() + ": binary mode refused: " + r.text);
}

FtpClient::~FtpClient() {
  try {
    quit();
  } catch (...) {
  }
}

FtpClient::Reply FtpClient::read_reply() {
  // Replies are "ddd text" or a multi-line block "ddd-..." ending with "ddd text".
  std::string first, line;
  while (true) {
    size_t nl;
    while ((nl = buffer_.find('\n')) == std::string::npos) {
      char b[1024];
      const size_t n = ctrl_.recv_some(b, sizeof b);
      if (n == 0) fail("FTP " + ctrl_.peer() + ": connection closed");
      buffer_.append(b, n);
    }
    line = buffer_.substr(0, nl);
    buffer_.erase(0, nl + 1);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (first.empty()) first = line;
    if (line.size() >= 4 && line.compare(0, 3, first, 0, 3) == 0 && line[3] == ' ') break;
    if (first.size() >= 4 && first[3] != '-') break;
  }
  Reply r{0, line};
  if (line.size() >= 3) r.code = std::atoi(line.substr(0, 3).c_str());
  return r;
}

FtpClient::Reply FtpClient::command(const std::string& line) {
  ctrl_.send_all(line + "\r\n");
  return read_reply();
}

void FtpClient::store(const std::string& name, const std::vector<uint8_t>& data) {
  Reply r = command("PASV");
  if (r.code != 227) fail("FTP PASV refused: " + r.text);
  const auto open = r.text.find('(');
  unsigned h[6];
  if (open == std::string::npos || std::sscanf(r.text.c_str() + open, "(%u,%u,%u,%u,%u,%u)", &h[0],
                                               &h[1], &h[2], &h[3], &h[4], &h[5]) != 6)
    fail("FTP: cannot parse PASV reply: " + r.text);
  // Connect to the control connection's address: the advertised one may be wrong (NAT).
  TcpConnection data_conn(ip_, static_cast<uint16_t>(h[4] * 256 + h[5]), timeout_s_);
  r = command("STOR " + name);
  if (r.code != 150 && r.code != 125) fail("FTP STOR " + name + " refused: " + r.text);
  data_conn.send_all(data.data(), data.size());
  data_conn.shutdown_write();
  char b[64];
  while (data_conn.recv_some(b, sizeof b) > 0) {
  }
  r = read_reply();
  if (r.code != 226 && r.code != 250) fail("FTP STOR " + name + " failed: " + r.text);
  r = command("SIZE " + name);
  if (r.code == 213) {
    const long long n = std::atoll(r.text.c_str() + 4);
    if (n != static_cast<long long>(data.size()))
      fail("FTP: " + name + " has " + std::to_string(n) + " bytes on the drone, expected " +
           std::to_string(data.size()));
  }
}

void FtpClient::quit() {
  if (closed_) return;
  closed_ = true;
  command("QUIT");
}

// ---- telnet -------------------------------------------------------------------------------------

namespace {
constexpr unsigned char IAC = 255, DONT = 254, DO = 253, WONT = 252, WILL = 251, SB = 250, SE = 240;
}

TelnetClient::TelnetClient(const std::string& ipv4, uint16_t port, double timeout_s)
    : conn_(ipv4, port, timeout_s) {
  // Swallow the banner and the first prompt.
  run("true");
}

void TelnetClient::pump(std::string* text) {
  unsigned char b[2048];
  const size_t n = conn_.recv_some(b, sizeof b);
  if (n == 0) fail("telnet " + conn_.peer() + ": connection closed");
  pending_.append(reinterpret_cast<char*>(b), n);
  size_t i = 0;
  std::string reply;
  while (i < pending_.size()) {
    const unsigned char c = static_cast<unsigned char>(pending_[i]);
    if (c != IAC) {
      if (c != 0) *text += static_cast<char>(c);
      ++i;
      continue;
    }
    if (i + 1 >= pending_.size()) break;  // incomplete sequence: wait for more
    const unsigned char cmd = static_cast<unsigned char>(pending_[i + 1]);
    if (cmd == IAC) {
      *text += static_cast<char>(IAC);
      i += 2;
    } else if (cmd == DO || cmd == DONT || cmd == WILL || cmd == WONT) {
      if (i + 2 >= pending_.size()) break;
      const unsigned char opt = static_cast<unsigned char>(pending_[i + 2]);
      // Refuse everything: a plain network virtual terminal is all a shell needs.
      if (cmd == DO)
        reply += {static_cast<char>(IAC), static_cast<char>(WONT), static_cast<char>(opt)};
      if (cmd == WILL)
        reply += {static_cast<char>(IAC), static_cast<char>(DONT), static_cast<char>(opt)};
      i += 3;
    } else if (cmd == SB) {
      const size_t end =
          pending_.find(std::string{static_cast<char>(IAC), static_cast<char>(SE)}, i);
      if (end == std::string::npos) break;
      i = end + 2;
    } else {
      i += 2;
    }
  }
  pending_.erase(0, i);
  if (!reply.empty()) conn_.send_all(reply);
}

TelnetClient::Result TelnetClient::run(const std::string& command) {
  const std::string id = std::to_string(++counter_);
  // The quotes split the marker in the echoed command line, so only the output matches.
  const std::string marker = "__TANDEM_DONE_" + id + "__ ";
  conn_.send_all(command + "; echo __TANDEM_\"\"DONE_" + id + "__ $?\r\n");
  std::string text;
  size_t at;
  while (true) {
    at = text.find(marker);
    if (at != std::string::npos && text.find('\n', at) != std::string::npos) break;
    pump(&text);
  }
  Result r;
  r.status = std::atoi(text.c_str() + at + marker.size());
  // Drop the echoed command line (if the server echoes) and prompts.
  std::string out;
  size_t pos = 0;
  const std::string body = text.substr(0, at);
  while (pos < body.size()) {
    size_t nl = body.find('\n', pos);
    if (nl == std::string::npos) nl = body.size();
    std::string line = body.substr(pos, nl - pos);
    pos = nl + 1;
    while (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.find("__TANDEM_\"\"DONE_") != std::string::npos) continue;
    out += line + "\n";
  }
  r.output = out;
  return r;
}

void TelnetClient::close() {
  try {
    conn_.send_all("exit\r\n");
  } catch (...) {
  }
}

}  // namespace tandem::deploy
