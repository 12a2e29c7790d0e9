#pragma once
// Threading for plugin loops: fracdem::parallel_for(n, body) runs body(k) for
// k in [0, n) on the OpenMP team with a static schedule, or on the calling
// thread when n is at most parallel_grain() (4096 unless changed). Small loops
// never enter OpenMP at all: even a one-thread team costs a futex call per
// region, more than the work.
// Results do not depend on the split: every element is computed the same way
// on any thread, and the sums below are of integers.
// In hot loops hoist the column pointers into locals and capture them by value
// ([=]): captured by reference, every store through a uint8_t* (which may
// alias anything) forces the pointers to be reloaded, measured 10–20 % slower.

namespace fracdem {

// The default of parallel_grain().
inline constexpr long kParallelGrain = 4096;

// The largest loop that stays on the calling thread. One kernel setting, so the
// kernel and every plugin split at the same size. The reference tests
// (tests/reference/) lower it to 1 so that their systems of a few dozen
// particles really run on two threads; a run never changes it.
long parallel_grain();
void set_parallel_grain(long n);  // n < 0: back to kParallelGrain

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

}  // namespace fracdem
