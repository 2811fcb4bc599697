// ParallelFor runs job(i) for every i in [0, n) on up to `threads` threads
// (the caller's thread among them), handing out indices one at a time, and
// returns when all are done. An exception thrown by a job is rethrown here
// after every thread has stopped (fastText's pattern). `job` must be safe to
// call concurrently for different i.
#ifndef GDA_AGENT_UTIL_PARALLEL_H_
#define GDA_AGENT_UTIL_PARALLEL_H_

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace gda {

template <typename Job>
void ParallelFor(int n, int threads, Job&& job) {
  if (n <= 0) return;
  threads = std::max(1, std::min(threads, n));
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mu;
  auto work = [&] {
    try {
      for (int i; (i = next++) < n;) job(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mu);
      if (!error) error = std::current_exception();
      next = n;  // the others stop at their next index
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace gda

#endif  // GDA_AGENT_UTIL_PARALLEL_H_
