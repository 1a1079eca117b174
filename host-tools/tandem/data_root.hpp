// Where the verbs find the tree's data files (simulation scenarios, follower/config,
// scripts/plot-follower-log): <prefix>/share/tandem when this tandem runs from an install
// (`cmake --install`, which copies them there with the same relative paths), otherwise
// the source tree it was built from.
#pragma once

#include <string>

namespace tandem::cli {

std::string data_root();
// The leader firmware `tandem sim` flies by default: <prefix>/share/tandem/firmware/leader.elf
// in an install (copied there by `cmake --install` when the build had one), else the
// build's own (the AVR sub-build's, or build/avr/bin/leader.elf without one).
std::string default_leader_elf();

}  // namespace tandem::cli
