#pragma once
// Counts heap allocations made through the global operator new while a scope is active. The
// replacement operators live in allocation_counter.cpp: link that file into a test binary to
// count (only one binary may define them).
#include <cstddef>

namespace snakeplan::test_support {

/// Number of global operator new calls (any form) while counting was on, since the last start.
class AllocationCounter {
 public:
  static void start() noexcept;
  static long long stop() noexcept;  ///< Stops counting and returns the count.
};

}  // namespace snakeplan::test_support
