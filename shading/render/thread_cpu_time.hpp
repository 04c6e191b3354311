#pragma once
// CPU time of the calling thread (POSIX CLOCK_THREAD_CPUTIME_ID): the time the thread ran,
// whatever else the machine was doing. Wall time is what a user waits for; the sum of the
// render threads' CPU times is the work, which a competing process does not inflate (only
// through shared caches), so `specshade bench` reports both.

#include <time.h>

namespace specshade {

inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace specshade
