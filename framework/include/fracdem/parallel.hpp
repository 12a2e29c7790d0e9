#pragma once
// Threading for plugin loops: fracdem::parallel_for(n, body) runs body(k) for
// k in [0, n) on the OpenMP team with a static schedule, or on the calling
// thread when n is below kParallelGrain. Small loops never enter OpenMP at all:
// even a one-thread team costs a futex call per region, more than the work.
// Results do not depend on the split: every element is computed the same way
// on any thread, and the sums below are of integers.
// In hot loops hoist the column pointers into locals and capture them by value
// ([=]): captured by reference, every store through a uint8_t* (which may
// alias anything) forces the pointers to be reloaded, measured 10–20 % slower.

namespace fracdem {

inline constexpr long kParallelGrain = 4096;

template <class Body>
inline void parallel_for(long n, Body&& body) {
  if (n > kParallelGrain) {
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
  if (n > kParallelGrain) {
#pragma omp parallel for schedule(static) reduction(+ : sum)
    for (long k = 0; k < n; ++k) sum += body(k);
  } else {
    for (long k = 0; k < n; ++k) sum += body(k);
  }
  return sum;
}

}  // namespace fracdem
