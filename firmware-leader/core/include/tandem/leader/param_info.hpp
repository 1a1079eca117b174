// Names, units and descriptions of the leader's parameters, for host tools (`tandem
// param`, docs). The firmware itself never needs the strings.
#pragma once

#include <stdint.h>

#include "tandem/leader/params.hpp"

namespace tandem {
namespace leader {

struct ParamInfo {
  const char* name;
  const char* unit;
  int16_t min;
  int16_t max;
  int16_t default_value;
  const char* doc;
};

// index < kParamCount.
const ParamInfo& param_info(uint8_t index);
// Index of the parameter called `name`, or -1.
int find_param(const char* name);

}  // namespace leader
}  // namespace tandem
