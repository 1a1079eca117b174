// Heap allocations counted while a test asks: link `tandem_alloc_counter`, which replaces
// the global operator new/delete (every form, the nothrow ones Catch2 uses included).
#pragma once

namespace tandem::test {

extern bool g_count_allocations;  // count while true
extern long g_allocations;        // operator new calls counted so far

}  // namespace tandem::test
