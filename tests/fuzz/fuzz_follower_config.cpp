// libFuzzer target: the follower's follower.yaml loader. Its documented error is
// std::invalid_argument with a message naming the key; any other exception, a crash
// or UB is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "tandem/follower/follower_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)tandem::follower::parse_follower_yaml(text, "fuzz.yaml");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
