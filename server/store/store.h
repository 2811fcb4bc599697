// A Store runs jobs against the service's database, in the order submitted,
// each one all or nothing: Submit queues a job and calls `done` once it has
// committed (or failed); Run submits and waits. A job may be run more than
// once before it commits (a batch-mate failed and the batch was rolled back):
// it writes to the database and assigns its results, nothing it cannot redo. StoreWriter is the real one
// (one SQLite writer thread, group commit); tests wrap it to inject failures.
// Implementations are thread-safe.
#ifndef GDA_SERVER_STORE_STORE_H_
#define GDA_SERVER_STORE_STORE_H_

#include <functional>

#include "agent/util/status.h"
#include "server/store/database.h"

namespace gda::store {

class Store {
 public:
  using Job = std::function<Status(Database&)>;
  // Called with the job's status (or the commit's, when the commit fails),
  // on the store's thread: keep it short, post work elsewhere.
  using Done = std::function<void(const Status&)>;

  virtual ~Store() = default;
  virtual void Submit(Job job, Done done) = 0;
  // Submit for a caller that holds no lock any `done` may take: when the store
  // is idle, the calling thread may commit the queued jobs and run their
  // callbacks itself instead of waking the store's thread (two thread
  // hand-offs less). The default is Submit.
  virtual void SubmitHere(Job job, Done done) { Submit(std::move(job), std::move(done)); }
  // Submits and waits; for callers off the I/O threads (CLI, worker pool).
  virtual Status Run(Job job) = 0;
};

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_STORE_H_
