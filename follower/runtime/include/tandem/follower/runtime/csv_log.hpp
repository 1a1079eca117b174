// The per-run CSV log: rows are appended to a reserved buffer and written out in
// blocks (every 64 KiB and at close), so a frame costs no system call and no allocation.
#pragma once

#include <cstdio>
#include <string>

namespace tandem::follower::runtime {

class CsvLog {
 public:
  // Opens (truncates) `path` and writes `header`; false with *error on failure.
  bool open(const std::string& path, const std::string& header, std::string* error);
  ~CsvLog() { close(); }
  std::string* row_buffer() { return &buf_; }  // append one row, then call row_done()
  void row_done();
  void close();
  bool failed() const { return failed_; }
  unsigned long rows() const { return rows_; }

 private:
  void flush();
  std::FILE* f_ = nullptr;
  std::string buf_;
  bool failed_ = false;
  unsigned long rows_ = 0;
};

}  // namespace tandem::follower::runtime
