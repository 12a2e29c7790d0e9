// The loop size below which fracdem::parallel_for stays on the calling thread
// (fracdem/parallel.hpp). Kept in the kernel library, so that the kernel and
// every plugin see the one value.
#include "fracdem/parallel.hpp"

#include <atomic>

namespace fracdem {

namespace {
std::atomic<long> grain{kParallelGrain};
}

long parallel_grain() { return grain.load(std::memory_order_relaxed); }

void set_parallel_grain(long n) { grain.store(n < 0 ? kParallelGrain : n, std::memory_order_relaxed); }

}  // namespace fracdem
