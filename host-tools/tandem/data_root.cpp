#include "data_root.hpp"

#include <filesystem>
#include <system_error>

namespace tandem::cli {

std::string data_root() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    // bin/tandem -> share/tandem; the marker is written by the install rules only.
    const fs::path share = self.parent_path().parent_path() / "share" / "tandem";
    if (fs::exists(share / "tandem-data", ec)) return share.string();
  }
  return TANDEM_SOURCE_DIR;
}

}  // namespace tandem::cli
