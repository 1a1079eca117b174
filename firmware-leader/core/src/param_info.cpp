#include "tandem/leader/param_info.hpp"

#include <string.h>

namespace tandem {
namespace leader {

namespace {
const ParamInfo kInfo[kParamCount] = {
#define TANDEM_X_PARAM_INFO(id, name, unit, min, max, def, doc) {#name, unit, min, max, def, doc},
    TANDEM_LEADER_PARAMS(TANDEM_X_PARAM_INFO)
#undef TANDEM_X_PARAM_INFO
};
}  // namespace

const ParamInfo& param_info(uint8_t index) {
  return kInfo[index < kParamCount ? index : 0];
}

int find_param(const char* name) {
  for (uint8_t i = 0; i < kParamCount; ++i)
    if (strcmp(kInfo[i].name, name) == 0) return i;
  return -1;
}

}  // namespace leader
}  // namespace tandem
