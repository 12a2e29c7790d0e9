// The loop size below which fracdem::parallel_for stays on the calling thread
// (fracdem/parallel.hpp). Kept in the kernel library, so that the kernel and
// every plugin see the one value.
#include "fracdem/parallel.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace fracdem {

namespace {

// FRACDEM_PARALLEL_GRAIN if it is a whole number >= 0, else kParallelGrain
// (with a message for a value that is set but unusable).
long start_value() {
  const char* env = std::getenv("FRACDEM_PARALLEL_GRAIN");
  if (!env || !*env) return kParallelGrain;
  // Digits only: strtol alone would take "-3", " 12" and "12abc".
  bool digits = true;
  for (const char* c = env; *c; ++c) digits &= *c >= '0' && *c <= '9';
  errno = 0;
  const long v = digits ? std::strtol(env, nullptr, 10) : -1;
  if (!digits || errno == ERANGE) {
    std::fprintf(stderr,
                 "fracdem: warning: FRACDEM_PARALLEL_GRAIN='%s' is not a whole number >= 0; "
                 "the parallel grain stays %ld\n",
                 env, kParallelGrain);
    return kParallelGrain;
  }
  return v;
}

// Read at the first use, not at library load: a function-local static is
// initialised once, thread-safely, whichever library asks first.
long start() {
  static const long v = start_value();
  return v;
}

std::atomic<long>& grain() {
  static std::atomic<long> g{start()};
  return g;
}

}  // namespace

long parallel_grain() { return grain().load(std::memory_order_relaxed); }

void set_parallel_grain(long n) { grain().store(n < 0 ? start() : n, std::memory_order_relaxed); }

}  // namespace fracdem
