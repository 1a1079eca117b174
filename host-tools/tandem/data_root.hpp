// Where the verbs find the tree's data files (simulation scenarios, follower/config,
// scripts/plot-follower-log): <prefix>/share/tandem when this tandem runs from an install
// (`cmake --install`, which copies them there with the same relative paths), otherwise
// the source tree it was built from.
#pragma once

#include <string>

namespace tandem::cli {

std::string data_root();

}  // namespace tandem::cli
