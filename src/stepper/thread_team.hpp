// A team of threads for one step (OpenMP when built with it, else one thread).
//
// Bit-identity across thread counts rests on two things: the kernels give each
// grain the same arithmetic whatever range a thread covers, and every thread
// rounds alike. The second is not automatic: FTZ/DAZ live in each thread's
// MXCSR, so the team copies the caller's control word into every thread.
#pragma once

#include <algorithm>
#include <utility>

#if defined(_OPENMP)
#include <omp.h>
#endif
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace gp::kernel {

// Threads this build can run (1 without OpenMP).
inline int available_threads() {
#if defined(_OPENMP)
  return omp_get_num_procs();
#else
  return 1;
#endif
}

// Part t of T of the range [begin, end), contiguous and in order.
inline std::pair<long, long> team_part(long begin, long end, int t, int T) {
  const long n = std::max(0L, end - begin);
  return {begin + n * t / T, begin + n * (t + 1) / T};
}

// Waits for every thread of the current team (no-op outside a team).
inline void team_barrier() {
#if defined(_OPENMP)
#pragma omp barrier
#endif
}

// Runs body(t, T) on T threads, each with the caller's floating-point control word.
template <class Body>
void run_team(int threads, Body&& body) {
#if defined(_OPENMP)
  if (threads > 1) {
#if defined(__SSE__)
    const unsigned csr = _mm_getcsr();
#endif
#pragma omp parallel num_threads(threads)
    {
#if defined(__SSE__)
      const unsigned saved = _mm_getcsr();
      _mm_setcsr(csr);
#endif
      body(omp_get_thread_num(), omp_get_num_threads());
#if defined(__SSE__)
      _mm_setcsr(saved);
#endif
    }
    return;
  }
#endif
  body(0, 1);
}

}  // namespace gp::kernel
