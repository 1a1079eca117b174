// TelnetClient on libcurl's TELNET: libcurl connects, answers the option negotiation and
// hands over the data bytes; this file turns them into one command at a time. libcurl
// polls the read callback every 100 ms (what to send) and calls the write callback with
// what arrived; both run inside curl_easy_perform(), which returns when the server
// closes the connection (after "exit") or a callback aborts.
#include <curl/curl.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "tandem/deploy/net_clients.hpp"

namespace tandem::deploy {

namespace {
using Clock = std::chrono::steady_clock;

// The quotes split the marker in the echoed command line, so only the output matches.
std::string marker_of(unsigned id) {
  return "__TANDEM_DONE_" + std::to_string(id) + "__ ";
}

// The output before the marker, without the echoed command line (if the server echoes)
// and carriage returns.
std::string output_before(const std::string& text, size_t at) {
  std::string out;
  size_t pos = 0;
  while (pos < at) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos || nl > at) nl = at;
    std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    while (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.find("__TANDEM_\"\"DONE_") == std::string::npos) out += line + "\n";
  }
  return out;
}

struct Session {
  const TelnetClient::Next* next = nullptr;
  std::string peer;
  double timeout_s = 15;
  std::string to_send, received, command;
  unsigned counter = 0;
  bool waiting = false, ended = false;
  Clock::time_point since = Clock::now();
  std::string error;
  std::exception_ptr thrown;

  void send(const std::string& cmd) {
    command = cmd;
    ++counter;
    to_send += cmd + "; echo __TANDEM_\"\"DONE_" + std::to_string(counter) + "__ $?\r\n";
    waiting = true;
    since = Clock::now();
  }
  // The command after `last` (the first one's banner and prompt are swallowed by "true").
  void advance(const TelnetClient::Result* last) {
    const auto cmd = (*next)(counter == 1 ? nullptr : last);
    if (cmd) {
      send(*cmd);
    } else {
      to_send += "exit\r\n";
      ended = true;
      since = Clock::now();
    }
  }
  // Finds the current command's marker in what arrived; then asks for the next one.
  void scan() {
    if (!waiting) return;
    const std::string marker = marker_of(counter);
    const size_t at = received.find(marker);
    if (at == std::string::npos || received.find('\n', at) == std::string::npos) return;
    TelnetClient::Result r;
    r.status = std::atoi(received.c_str() + at + marker.size());
    r.output = output_before(received, at);
    received.erase(0, received.find('\n', at) + 1);
    waiting = false;
    advance(&r);
  }
};

size_t on_data(char* data, size_t size, size_t n, void* user) {
  auto* s = static_cast<Session*>(user);
  for (size_t i = 0; i < size * n; ++i)
    if (data[i] != '\0') s->received += data[i];
  try {
    s->scan();
  } catch (...) {
    s->thrown = std::current_exception();
    return 0;  // aborts the transfer; the exception is rethrown after it
  }
  return size * n;
}

size_t send_pending(char* buf, size_t size, size_t n, void* user) {
  auto* s = static_cast<Session*>(user);
  const double waited = std::chrono::duration<double>(Clock::now() - s->since).count();
  if (s->to_send.empty() && waited > s->timeout_s) {
    s->error = s->ended ? ""
                        : "telnet " + s->peer + ": no answer to '" + s->command + "' within " +
                              std::to_string(static_cast<int>(s->timeout_s)) + " s";
    return CURL_READFUNC_ABORT;
  }
  const size_t chunk = std::min(size * n, s->to_send.size());
  std::memcpy(buf, s->to_send.data(), chunk);
  s->to_send.erase(0, chunk);
  return chunk;
}
}  // namespace

TelnetClient::TelnetClient(const std::string& ipv4, uint16_t port, double timeout_s)
    : ip_(ipv4), port_(port), timeout_s_(timeout_s) {}

void TelnetClient::session(const Next& next) {
  Session s;
  s.next = &next;
  s.peer = ip_ + ":" + std::to_string(port_);
  s.timeout_s = timeout_s_;
  s.send("true");
  CURL* c = curl_easy_init();
  if (!c) throw std::runtime_error("libcurl: cannot initialise");
  char errbuf[CURL_ERROR_SIZE] = {};
  const std::string url = "telnet://" + s.peer;
  curl_easy_setopt(c, CURLOPT_URL, url.c_str());
  curl_easy_setopt(c, CURLOPT_ERRORBUFFER, errbuf);
  curl_easy_setopt(c, CURLOPT_CONNECTTIMEOUT_MS, static_cast<long>(timeout_s_ * 1000));
  curl_easy_setopt(c, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(c, CURLOPT_WRITEFUNCTION, on_data);
  curl_easy_setopt(c, CURLOPT_WRITEDATA, &s);
  curl_easy_setopt(c, CURLOPT_READFUNCTION, send_pending);
  curl_easy_setopt(c, CURLOPT_READDATA, &s);
  const CURLcode rc = curl_easy_perform(c);
  curl_easy_cleanup(c);
  if (s.thrown) std::rethrow_exception(s.thrown);
  if (!s.error.empty()) throw std::runtime_error(s.error);
  if (rc == CURLE_COULDNT_CONNECT || (rc == CURLE_OPERATION_TIMEDOUT && s.counter <= 1))
    throw std::runtime_error("cannot connect to " + s.peer +
                             " (telnet): " + (*errbuf ? errbuf : curl_easy_strerror(rc)));
  if (rc != CURLE_OK && !s.ended)
    throw std::runtime_error("telnet " + s.peer + ": " +
                             (*errbuf ? errbuf : curl_easy_strerror(rc)));
  if (!s.ended)
    throw std::runtime_error("telnet " + s.peer + ": connection closed during '" + s.command + "'");
}

TelnetClient::Result TelnetClient::run(const std::string& command) {
  Result result;
  bool sent = false;
  session([&](const Result* last) -> std::optional<std::string> {
    if (last) result = *last;
    if (sent) return std::nullopt;
    sent = true;
    return command;
  });
  return result;
}

}  // namespace tandem::deploy
