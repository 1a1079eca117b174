// The replaced global allocation functions behind alloc_counter.hpp. All forms are
// replaced together: a library nothrow new paired with this delete would be an
// alloc-dealloc mismatch under ASan.
#include "tandem/test/alloc_counter.hpp"

#include <cstdlib>
#include <new>

namespace tandem::test {
bool g_count_allocations = false;
long g_allocations = 0;
}  // namespace tandem::test

void* operator new(std::size_t n) {
  if (tandem::test::g_count_allocations) ++tandem::test::g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (tandem::test::g_count_allocations) ++tandem::test::g_allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept {
  return operator new(n, t);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
