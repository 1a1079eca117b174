#include "data_root.hpp"

#include <filesystem>
#include <system_error>

namespace tandem::cli {

namespace {
// <prefix>/share/tandem when this tandem runs from an install (bin/tandem -> share/tandem;
// the marker is written by the install rules only), else empty.
std::string install_share() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path share = self.parent_path().parent_path() / "share" / "tandem";
  return fs::exists(share / "tandem-data", ec) ? share.string() : "";
}
}  // namespace

std::string data_root() {
  const std::string share = install_share();
  return share.empty() ? TANDEM_SOURCE_DIR : share;
}

std::string default_leader_elf() {
  const std::string share = install_share();
  return share.empty() ? TANDEM_DEFAULT_LEADER_ELF : share + "/firmware/leader.elf";
}

}  // namespace tandem::cli
