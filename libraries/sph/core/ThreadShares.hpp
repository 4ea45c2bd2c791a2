#pragma once
// One OpenMP region in which each thread takes a contiguous share [begin, end)
// of n items. Models call a law once per share (one virtual call per thread and
// loop, not per particle); a region of its own per law would cost its start,
// ~3 us a step (+11 % on a 150-particle case).
#include <omp.h>

namespace sph {

template <class F>
void forThreadShares(long n, F&& share) {
#pragma omp parallel
    {
        const long T = omp_get_num_threads(), t = omp_get_thread_num();
        share(n * t / T, n * (t + 1) / T);
    }
}

}  // namespace sph
