#pragma once
// Threading policy for plugin loops. Loops shorter than kParallelGrain run on
// the calling thread: waking a team costs more than the work (and on a loaded
// machine spinning workers cost far more). Results do not depend on it, since
// every element is computed the same way on any thread.

namespace fracdem {
inline constexpr long kParallelGrain = 4096;
}
