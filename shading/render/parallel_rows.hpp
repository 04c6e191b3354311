#pragma once
// Image rows spread over threads: thread t of T takes rows t, t + T, t + 2T, ... (interleaved,
// so that the expensive rows of an object in the middle of the image are shared).

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace specshade {

// The thread count for `requested` (0 or less: one per hardware thread), at least 1.
inline int thread_count(int requested) {
  return std::max(1, requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency()));
}

// Runs rows(thread, threads) on thread_count(requested) threads, the calling thread being
// thread 0; an exception thrown in any of them is rethrown here after all have finished.
template <class Rows>
void run_on_threads(int requested, const Rows& rows) {
  const int threads = thread_count(requested);
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  auto guarded = [&](int t) {
    try {
      rows(t, threads);
    } catch (...) {
      errors[static_cast<std::size_t>(t)] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(guarded, t);
  guarded(0);
  for (auto& w : workers) w.join();
  for (const auto& error : errors)
    if (error) std::rethrow_exception(error);
}

}  // namespace specshade
