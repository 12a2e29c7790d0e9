#pragma once
// Threading for plugin loops: fracdem::parallel_for(n, body) runs body(k) for
// k in [0, n) on the OpenMP team with a static schedule, or on the calling
// thread when n is at most parallel_grain() (4096 unless changed). Small loops
// never enter OpenMP at all: even a one-thread team costs a futex call per
// region, more than the work.
// Results do not depend on the split: every element is computed the same way
// on any thread; counts and maxima are order-free, and parallel_sum() adds
// doubles in a partition fixed by n alone, never by the team.
// In hot loops hoist the column pointers into locals and capture them by value
// ([=]): captured by reference, every store through a uint8_t* (which may
// alias anything) forces the pointers to be reloaded, measured 10–20 % slower.

#include <algorithm>
#include <vector>

namespace fracdem {

// The default of parallel_grain().
inline constexpr long kParallelGrain = 4096;

// The largest loop that stays on the calling thread. One kernel setting, so the
// kernel and every plugin split at the same size.
// Its start value is the environment variable FRACDEM_PARALLEL_GRAIN when that
// is a whole number >= 0 (read once, at the first call), else kParallelGrain.
// A value that is not (negative, not a number, trailing characters, too large)
// is reported once on stderr and kParallelGrain is kept: a typo must not stop a
// run, and the message says the setting had no effect. An empty value counts
// as unset. FRACDEM_PARALLEL_GRAIN=1 makes even a test scene of a few dozen
// particles split across the team (tests/reliability/test_threads.cpp); the
// reference tests (tests/reference/) lower it to 1 the same way from inside the
// process with set_parallel_grain.
long parallel_grain();
void set_parallel_grain(long n);  // n < 0: back to the start value

template <class Body>
inline void parallel_for(long n, Body&& body) {
  if (n > parallel_grain()) {
#pragma omp parallel for schedule(static)
    for (long k = 0; k < n; ++k) body(k);
  } else {
    for (long k = 0; k < n; ++k) body(k);
  }
}

// Sum of body(k) over [0, n) for an integer-valued body (a count): exact, so
// the same for any thread count.
template <class Body>
inline long parallel_count(long n, Body&& body) {
  long sum = 0;
  if (n > parallel_grain()) {
#pragma omp parallel for schedule(static) reduction(+ : sum)
    for (long k = 0; k < n; ++k) sum += body(k);
  } else {
    for (long k = 0; k < n; ++k) sum += body(k);
  }
  return sum;
}

// Largest of `init` and body(k) over [0, n), compared with std::max as a serial
// loop would (a NaN body value is skipped, as std::max(r, NaN) keeps r): the
// maximum of non-NaN values does not depend on the order, so neither on the team
// (but for the sign of a zero: give it magnitudes, as |f| is).
template <class Body>
inline double parallel_max(long n, double init, Body&& body) {
  double r = init;
  if (n > parallel_grain()) {
#pragma omp parallel
    {
      double local = init;
#pragma omp for schedule(static) nowait
      for (long k = 0; k < n; ++k) local = std::max(local, body(k));
#pragma omp critical(fracdem_parallel_max)
      r = std::max(r, local);
    }
  } else {
    for (long k = 0; k < n; ++k) r = std::max(r, body(k));
  }
  return r;
}

// The block of parallel_sum() and parallel_add(): the partition depends on n only.
inline constexpr long kSumBlock = 4096;

// A sum of doubles, the same bits for any thread count and any grain: [0, n) is
// cut into blocks of kSumBlock elements, body(k, s) adds element k's terms into
// the block's sum s in index order (as many terms as it likes, in its own
// order), and the block sums are then added in block order. A team only decides
// who sums which block. For n <= kSumBlock this is exactly the serial loop
// `for k: body(k, s)` from s = 0, so small systems sum as they always did;
// above, the rounding differs from one long serial loop (no worse: two levels
// of a pairwise sum).
template <class Body>
inline double parallel_add(long n, Body&& body) {
  if (n <= kSumBlock) {
    double s = 0;
    for (long k = 0; k < n; ++k) body(k, s);
    return s;
  }
  const long blocks = (n + kSumBlock - 1) / kSumBlock;
  // Up to 256 blocks (a million elements) on the stack: no allocation in a step.
  double small[256];
  std::vector<double> large;
  double* part = small;
  if (blocks > 256) large.resize(blocks), part = large.data();
  auto block = [&](long b) {
    const long end = std::min(n, (b + 1) * kSumBlock);
    double s = 0;
    for (long k = b * kSumBlock; k < end; ++k) body(k, s);
    part[b] = s;
  };
  if (n > parallel_grain()) {
#pragma omp parallel for schedule(static)
    for (long b = 0; b < blocks; ++b) block(b);
  } else {
    for (long b = 0; b < blocks; ++b) block(b);
  }
  double s = 0;
  for (long b = 0; b < blocks; ++b) s += part[b];
  return s;
}

// Sum of body(k) over [0, n), with parallel_add()'s fixed blocks.
template <class Body>
inline double parallel_sum(long n, Body&& body) {
  return parallel_add(n, [&](long k, double& s) { s += body(k); });
}

}  // namespace fracdem
