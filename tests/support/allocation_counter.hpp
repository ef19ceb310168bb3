#pragma once

// Counts the heap allocations of the executable that links allocation_counter.cpp (which replaces the global
// operator new), to show that a hot path allocates nothing once its buffers have grown.

namespace vsnav::testutil {

/// The number of calls to operator new (all forms) since the program started.
long allocation_count();

}  // namespace vsnav::testutil
