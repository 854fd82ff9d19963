// Counts heap allocations made by this process, so that benchmarks can show a call allocates nothing.
#pragma once

#include <cstdint>

namespace bench {

/// The number of calls to the global operator new since the process started.
std::uint64_t allocationCount();

}  // namespace bench
