#include "tandem/follower/runtime/csv_log.hpp"

#include <cerrno>
#include <cstring>

namespace tandem::follower::runtime {

namespace {
constexpr size_t kBlock = 64 * 1024;
}

bool CsvLog::open(const std::string& path, const std::string& header, std::string* error) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) {
    *error = "cannot write log " + path + ": " + std::strerror(errno);
    return false;
  }
  buf_.reserve(2 * kBlock);
  buf_ = header;
  if (buf_.empty() || buf_.back() != '\n') buf_ += '\n';
  flush();
  return true;
}

void CsvLog::row_done() {
  ++rows_;
  if (buf_.size() >= kBlock) flush();
}

void CsvLog::flush() {
  if (!f_ || buf_.empty()) return;
  if (std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size() || std::fflush(f_) != 0)
    failed_ = true;  // disk full: the flight goes on, the log is incomplete (reported)
  buf_.clear();
}

void CsvLog::close() {
  flush();
  if (f_) std::fclose(f_);
  f_ = nullptr;
}

}  // namespace tandem::follower::runtime
