#pragma once
// Image rows spread over threads. The rows are handed out one at a time, in order, to whichever
// thread asks next (a shared counter): a thread that is slowed down — by another process on its
// core, or by rows dense with objects — takes fewer rows instead of holding the others up at the
// end. What a row computes does not depend on the thread that computes it.

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace specshade {

// The thread count for `requested` (0 or less: one per hardware thread), at least 1.
inline int thread_count(int requested) {
  return std::max(1, requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency()));
}

// Rows 0 .. count − 1, each handed out once.
class RowQueue {
 public:
  explicit RowQueue(int count) : count_(count) {}
  RowQueue(const RowQueue&) = delete;
  RowQueue& operator=(const RowQueue&) = delete;

  // The next row into `row`; false when every row has been handed out.
  bool next(int& row) {
    row = next_.fetch_add(1, std::memory_order_relaxed);
    return row < count_;
  }

 private:
  std::atomic<int> next_{0};
  const int count_;
};

// Runs rows(thread, queue) on thread_count(requested) threads, the calling thread being thread
// 0, with one RowQueue of row_count rows for all; an exception thrown in any of them is rethrown
// here after all have finished.
template <class Rows>
void run_on_rows(int requested, int row_count, const Rows& rows) {
  const int threads = thread_count(requested);
  RowQueue queue(row_count);
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  auto guarded = [&](int t) {
    try {
      rows(t, queue);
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
