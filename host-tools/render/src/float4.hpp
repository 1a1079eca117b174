// Four floats in one SSE/NEON register (GCC/Clang vector extension): element-wise IEEE
// arithmetic, so a sum or quotient rounds exactly as the scalar one.
#pragma once

#include <cstring>

namespace tandem::render::detail {

typedef float Float4 __attribute__((vector_size(16)));

inline Float4 load4(const float* p) {
  Float4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store4(float* p, Float4 v) {
  std::memcpy(p, &v, sizeof v);
}

inline Float4 splat(float v) {
  return Float4{0, 0, 0, 0} + v;
}

}  // namespace tandem::render::detail
