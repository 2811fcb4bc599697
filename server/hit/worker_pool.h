// A WorkerPool runs posted jobs on a few threads, so that agent turns (CPU
// work: parsing, grounding) and store round trips stay off the I/O threads.
// Post is thread-safe; the destructor finishes queued jobs and joins.
#ifndef GDA_SERVER_HIT_WORKER_POOL_H_
#define GDA_SERVER_HIT_WORKER_POOL_H_

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace gda::hit {

class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();  // Shutdown()
  // Finishes the queued jobs and joins; later Posts are kept but never run.
  void Shutdown();
  // Jobs must not throw; an exception is logged and dropped.
  void Post(std::function<void()> job);
  size_t queued() const;

 private:
  void Loop();
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_WORKER_POOL_H_
