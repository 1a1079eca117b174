#include "tandem/deploy/net_clients.hpp"

#include <curl/curl.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace tandem::deploy {

namespace {
[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what);
}

CURL* new_handle() {
  static const CURLcode global = curl_global_init(CURL_GLOBAL_DEFAULT);
  CURL* c = global == CURLE_OK ? curl_easy_init() : nullptr;
  if (!c) fail("libcurl: cannot initialise");
  return c;
}

// "Failed to connect to 127.0.0.1 port 1 after 0 ms: Couldn't connect to server".
std::string why(CURLcode rc, const char* errbuf) {
  return errbuf && *errbuf ? std::string(errbuf) : std::string(curl_easy_strerror(rc));
}

bool is_connect_error(CURLcode rc) {
  return rc == CURLE_COULDNT_CONNECT || rc == CURLE_OPERATION_TIMEDOUT ||
         rc == CURLE_COULDNT_RESOLVE_HOST;
}

void check_ipv4(const std::string& ipv4) {
  unsigned a, b, c, d;
  char tail;
  if (std::sscanf(ipv4.c_str(), "%u.%u.%u.%u%c", &a, &b, &c, &d, &tail) != 4 || a > 255 ||
      b > 255 || c > 255 || d > 255)
    fail("'" + ipv4 + "' is not a numeric IPv4 address");
}

struct Upload {
  const std::vector<uint8_t>* data;
  size_t at = 0;
};
size_t read_upload(char* buf, size_t size, size_t n, void* user) {
  auto* u = static_cast<Upload*>(user);
  const size_t chunk = std::min(size * n, u->data->size() - u->at);
  std::memcpy(buf, u->data->data() + u->at, chunk);
  u->at += chunk;
  return chunk;
}
size_t discard(char*, size_t size, size_t n, void*) {
  return size * n;
}
}  // namespace

// ---- FTP ----------------------------------------------------------------------------------------

FtpClient::FtpClient(const std::string& ipv4, uint16_t port, double timeout_s)
    : peer_(ipv4 + ":" + std::to_string(port)), base_url_("ftp://" + peer_ + "/") {
  check_ipv4(ipv4);
  curl_ = new_handle();
  const long timeout_ms = static_cast<long>(timeout_s * 1000);
  curl_easy_setopt(curl_, CURLOPT_ERRORBUFFER, error_);
  curl_easy_setopt(curl_, CURLOPT_USERPWD, "anonymous:tandem@");
  curl_easy_setopt(curl_, CURLOPT_CONNECTTIMEOUT_MS, timeout_ms);
  curl_easy_setopt(curl_, CURLOPT_SERVER_RESPONSE_TIMEOUT, static_cast<long>(timeout_s + 0.999));
  // A stalled transfer (Wi-Fi gone) fails instead of hanging: < 1 byte/s for timeout_s.
  curl_easy_setopt(curl_, CURLOPT_LOW_SPEED_LIMIT, 1L);
  curl_easy_setopt(curl_, CURLOPT_LOW_SPEED_TIME, static_cast<long>(timeout_s + 0.999));
  // Passive data connections go to the control connection's address (NAT-safe).
  curl_easy_setopt(curl_, CURLOPT_FTP_SKIP_PASV_IP, 1L);
  curl_easy_setopt(curl_, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(curl_, CURLOPT_WRITEFUNCTION, discard);
}

FtpClient::~FtpClient() {
  quit();
}

void FtpClient::perform(const std::string& what) {
  error_[0] = '\0';
  const CURLcode rc = curl_easy_perform(curl_);
  if (rc == CURLE_OK) return;
  if (is_connect_error(rc) && std::strstr(error_, "connect"))
    fail("cannot connect to " + peer_ + " (FTP): " + why(rc, error_));
  fail("FTP " + peer_ + ": " + what + ": " + why(rc, error_));
}

void FtpClient::store(const std::string& name, const std::vector<uint8_t>& data) {
  char* escaped = curl_easy_escape(curl_, name.c_str(), static_cast<int>(name.size()));
  const std::string url = base_url_ + (escaped ? escaped : name);
  curl_free(escaped);
  Upload up{&data};
  curl_easy_setopt(curl_, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl_, CURLOPT_NOBODY, 0L);
  curl_easy_setopt(curl_, CURLOPT_UPLOAD, 1L);
  curl_easy_setopt(curl_, CURLOPT_READFUNCTION, read_upload);
  curl_easy_setopt(curl_, CURLOPT_READDATA, &up);
  curl_easy_setopt(curl_, CURLOPT_INFILESIZE_LARGE, static_cast<curl_off_t>(data.size()));
  perform("STOR " + name);
  // Read the size back (SIZE) over the same control connection.
  curl_easy_setopt(curl_, CURLOPT_UPLOAD, 0L);
  curl_easy_setopt(curl_, CURLOPT_NOBODY, 1L);
  perform("SIZE " + name);
  curl_off_t size = -1;
  curl_easy_getinfo(curl_, CURLINFO_CONTENT_LENGTH_DOWNLOAD_T, &size);
  if (size >= 0 && size != static_cast<curl_off_t>(data.size()))
    fail("FTP: " + name + " has " + std::to_string(size) + " bytes on the drone, expected " +
         std::to_string(data.size()));
}

void FtpClient::quit() {
  // Cleaning up the handle sends QUIT on its open control connection.
  if (curl_) curl_easy_cleanup(curl_);
  curl_ = nullptr;
}

}  // namespace tandem::deploy
