#include "tandem/serial/serial_port.hpp"

#include <libserialport.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace tandem::serial {

namespace {
std::string last_error() {
  char* m = sp_last_error_message();
  std::string s = m ? m : "unknown error";
  sp_free_error_message(m);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r'))
    s.pop_back();
  return s;
}
}  // namespace

std::string libserialport_name(const std::string& link) {
  std::string abs = link;
  if (abs.empty() || abs[0] != '/') {
    char cwd[PATH_MAX];
    if (::getcwd(cwd, sizeof cwd)) abs = std::string(cwd) + "/" + link;
  }
  return "/dev/../../../.." + abs;
}

SerialPort::SerialPort(const std::string& path, int baud) : path_(path) {
  if (sp_get_port_by_name(path.c_str(), &port_) != SP_OK) {
    // Not a device under /sys/class/tty (a pty, a socat link): name it through a
    // symlink, which libserialport's readlink() accepts.
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0)
      throw std::runtime_error(path + ": no such serial port (" + std::strerror(errno) + ")");
    std::string link = path;
    if (!S_ISLNK(st.st_mode)) {
      const char* tmp = std::getenv("TMPDIR");
      std::string dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/tandem-serial-XXXXXX";
      if (!::mkdtemp(dir.data()))
        throw std::runtime_error(path +
                                 ": cannot make a temporary symlink: " + std::strerror(errno));
      temp_dir_ = dir;
      temp_link_ = dir + "/port";
      char resolved[PATH_MAX];
      const std::string target = ::realpath(path.c_str(), resolved) ? resolved : path;
      if (::symlink(target.c_str(), temp_link_.c_str()) != 0) {
        ::rmdir(temp_dir_.c_str());
        throw std::runtime_error(path +
                                 ": cannot make a temporary symlink: " + std::strerror(errno));
      }
      link = temp_link_;
    }
    if (sp_get_port_by_name(libserialport_name(link).c_str(), &port_) != SP_OK) {
      const std::string why = last_error();
      cleanup_link();
      throw std::runtime_error(path + ": no such serial port (" + why + ")");
    }
  }
  if (sp_open(port_, SP_MODE_READ_WRITE) != SP_OK) {
    const std::string why = last_error();
    sp_free_port(port_);
    port_ = nullptr;
    cleanup_link();
    std::string hint;
    if (why.find("TIOCM") != std::string::npos || why.find("ioctl") != std::string::npos)
      hint =
          "; libserialport cannot open ptys (no modem lines): use a real adapter, or see "
          "tests/serial-tools for the test shim";
    throw std::runtime_error(path + ": cannot open: " + why + hint);
  }
  sp_port_config* c = nullptr;
  bool ok = sp_new_config(&c) == SP_OK;
  ok = ok && sp_get_config(port_, c) == SP_OK;
  ok = ok && sp_set_config_baudrate(c, baud) == SP_OK && sp_set_config_bits(c, 8) == SP_OK &&
       sp_set_config_parity(c, SP_PARITY_NONE) == SP_OK && sp_set_config_stopbits(c, 1) == SP_OK &&
       sp_set_config_flowcontrol(c, SP_FLOWCONTROL_NONE) == SP_OK &&
       sp_set_config(port_, c) == SP_OK;
  if (c) sp_free_config(c);
  if (!ok) {
    const std::string why = last_error();
    sp_close(port_);
    sp_free_port(port_);
    port_ = nullptr;
    cleanup_link();
    throw std::runtime_error(path + ": cannot configure " + std::to_string(baud) + " 8N1: " + why);
  }
}

SerialPort::~SerialPort() {
  if (port_) {
    sp_close(port_);
    sp_free_port(port_);
  }
  cleanup_link();
}

void SerialPort::cleanup_link() {
  if (!temp_link_.empty()) ::unlink(temp_link_.c_str());
  if (!temp_dir_.empty()) ::rmdir(temp_dir_.c_str());
  temp_link_.clear();
  temp_dir_.clear();
}

void SerialPort::write_all(const uint8_t* data, size_t n, unsigned timeout_ms) {
  const sp_return r = sp_blocking_write(port_, data, n, timeout_ms);
  if (r < 0) throw std::runtime_error(path_ + ": write failed: " + last_error());
  if (static_cast<size_t>(r) != n) throw std::runtime_error(path_ + ": write timed out");
}

size_t SerialPort::read_some(uint8_t* buf, size_t cap, unsigned timeout_ms) {
  const sp_return r = sp_blocking_read_next(port_, buf, cap, timeout_ms);
  if (r < 0) throw std::runtime_error(path_ + ": read failed: " + last_error());
  return static_cast<size_t>(r);
}

void SerialPort::drain() {
  sp_drain(port_);
}

}  // namespace tandem::serial
