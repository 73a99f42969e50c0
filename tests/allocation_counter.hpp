// Bytes allocated by operator new in this test program, for tests that assert how much work a call does by
// counting (not timing) it.  The counter is the program's replacement of the global operator new
// (allocation_counter.cpp); sanitizer builds keep their own allocator and count nothing (available() is false).
#pragma once

#include <cstddef>

namespace hsig::test {

/// True when the counting operator new is linked (not under AddressSanitizer or ThreadSanitizer).
bool allocation_counting_available();
/// Bytes requested from operator new so far, by every thread.
std::size_t allocated_bytes();

}  // namespace hsig::test
