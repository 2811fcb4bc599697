// A StoreWriter is the service's single SQLite writer: one thread owns the
// Database and runs submitted jobs in order. Jobs queued together share one
// transaction (group commit), and every job's callback runs only after that
// transaction has committed, so a reply sent from a callback is never ahead of
// the disk (the Store the service runs on). A failing job takes nothing else
// down: its batch is rolled back and run again with a savepoint per job, so a
// job may run twice and must keep its effects to the database and to results
// it assigns (store.h). SubmitHere lets the submitting thread be the writer
// while the writer thread is idle, and Run runs its job on the caller's thread
// when nothing is queued; one batch runs at a time either way. Checkpoints
// (the WAL copied into the database, with an fsync) run on the writer thread
// only, so that a submitter's thread never waits for the disk's flush.
// Submit/SubmitHere/Run are thread-safe.
#ifndef GDA_SERVER_STORE_STORE_WRITER_H_
#define GDA_SERVER_STORE_STORE_WRITER_H_

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "agent/util/status.h"
#include "server/store/database.h"
#include "server/store/store.h"

namespace gda::store {

class StoreWriter : public Store {
 public:
  // Takes ownership of `db` and starts the writer thread.
  explicit StoreWriter(std::unique_ptr<Database> db);
  ~StoreWriter() override;  // drains the queue, then joins

  void Submit(Job job, Done done) override;
  void SubmitHere(Job job, Done done) override;
  Status Run(Job job) override;
  // Jobs committed so far (for tests and metrics).
  uint64_t committed() const;
  uint64_t transactions() const;

 private:
  struct Entry {
    Job job;
    Done done;
  };
  void Loop();
  // With mu_ held and nothing writing: takes up to kMaxBatch queued jobs and marks writing_.
  std::vector<Entry> TakeBatch();
  // One transaction for `batch` (see above), then each callback; mu_ not held.
  void RunBatch(std::vector<Entry>& batch);
  // Ends a batch run off the writer thread: clears writing_, wakes the writer for what came meanwhile.
  void Release();
  Status RunJob(const Job& job);  // an exception becomes an IoError

  std::unique_ptr<Database> db_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Entry> queue_;
  bool stopping_ = false;
  bool writing_ = false;  // a batch is running (on the writer thread or a submitter's)
  bool checkpoint_due_ = false;  // the WAL has grown past kCheckpointFrames
  uint64_t committed_ = 0, transactions_ = 0;
  std::thread thread_;
};

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_STORE_WRITER_H_
