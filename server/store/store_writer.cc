#include "server/store/store_writer.h"

#include <spdlog/spdlog.h>

#include <future>

namespace gda::store {

namespace {
// SQLite's own automatic checkpoint interval (PRAGMA wal_autocheckpoint), in frames.
constexpr int kCheckpointFrames = 1000;
}  // namespace

StoreWriter::StoreWriter(std::unique_ptr<Database> db) : db_(std::move(db)) {
  db_->TakeOverCheckpoints();
  thread_ = std::thread([this] { Loop(); });
}

StoreWriter::~StoreWriter() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void StoreWriter::Submit(Job job, Done done) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    queue_.push_back({std::move(job), std::move(done)});
  }
  cv_.notify_one();
}

void StoreWriter::SubmitHere(Job job, Done done) {
  std::vector<Entry> batch;
  {
    std::lock_guard<std::mutex> lock(mu_);
    queue_.push_back({std::move(job), std::move(done)});
    if (writing_ || stopping_) return cv_.notify_one();  // the writer thread (or the running batch's owner) takes it
    batch = TakeBatch();
  }
  try {
    RunBatch(batch);
  } catch (...) {  // a callback threw: the store must not stay marked busy
    Release();
    throw;
  }
  Release();
}

void StoreWriter::Release() {
  bool more;
  {
    std::lock_guard<std::mutex> lock(mu_);
    writing_ = false;
    if (db_->wal_frames() >= kCheckpointFrames) checkpoint_due_ = true;
    more = !queue_.empty() || stopping_ || checkpoint_due_;
  }
  // What came meanwhile goes to the writer thread: this caller has its own work.
  if (more) cv_.notify_one();
}

Status StoreWriter::Run(Job job) {
  {
    std::unique_lock<std::mutex> lock(mu_);
    if (!writing_ && !stopping_ && queue_.empty()) {
      // Idle: the job alone, in its own transaction, on the caller's thread.
      // No other job's callback runs here (the caller may hold a lock one takes).
      writing_ = true;
      lock.unlock();
      Status result;
      std::vector<Entry> batch;
      batch.push_back({std::move(job), [&result](const Status& s) { result = s; }});
      RunBatch(batch);
      Release();
      return result;
    }
  }
  std::promise<Status> promise;
  auto future = promise.get_future();
  Submit(std::move(job), [&promise](const Status& s) { promise.set_value(s); });
  return future.get();
}

uint64_t StoreWriter::committed() const {
  std::lock_guard<std::mutex> lock(mu_);
  return committed_;
}
uint64_t StoreWriter::transactions() const {
  std::lock_guard<std::mutex> lock(mu_);
  return transactions_;
}

Status StoreWriter::RunJob(const Job& job) {
  try {
    return job(*db_);
  } catch (const std::exception& e) {
    return Status::IoError(std::string("store job threw: ") + e.what());
  }
}

// At most this many jobs share a transaction, so one slow batch cannot hold
// every reply back for long.
constexpr size_t kMaxBatch = 256;

std::vector<StoreWriter::Entry> StoreWriter::TakeBatch() {
  std::vector<Entry> batch;
  while (!queue_.empty() && batch.size() < kMaxBatch) {
    batch.push_back(std::move(queue_.front()));
    queue_.pop_front();
  }
  writing_ = true;
  return batch;
}

void StoreWriter::Loop() {
  for (;;) {
    std::vector<Entry> batch;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return (stopping_ || checkpoint_due_ || !queue_.empty()) && !writing_; });
      if (checkpoint_due_) {
        checkpoint_due_ = false;
        writing_ = true;
        lock.unlock();
        if (Status s = db_->CheckpointPassive(); !s.ok()) spdlog::warn("store: {}", s.message());
        lock.lock();
        writing_ = false;
        continue;
      }
      if (queue_.empty()) return;  // stopping and drained
      batch = TakeBatch();
    }
    RunBatch(batch);
    std::lock_guard<std::mutex> lock(mu_);
    writing_ = false;
    checkpoint_due_ = db_->wal_frames() >= kCheckpointFrames;
  }
}

void StoreWriter::RunBatch(std::vector<Entry>& batch) {
  std::vector<Status> results(batch.size());
  Status begin = db_->ExecCached("BEGIN IMMEDIATE");
  Status batch_status = begin;
  // First the whole batch without savepoints (a savepoint makes SQLite copy
  // every page a job touches into a sub-journal: a tenth of a turn's cost).
  // When a job fails, the batch is rolled back and run again below, each job
  // in its own savepoint, so that the failing one is undone alone.
  bool all_ok = begin.ok();
  for (size_t i = 0; i < batch.size() && all_ok; ++i) {
    results[i] = RunJob(batch[i].job);
    all_ok = results[i].ok();
  }
  if (begin.ok() && !all_ok) {
    if (Status rollback = db_->Exec("ROLLBACK"); !rollback.ok()) batch_status = rollback;
    else batch_status = begin = db_->ExecCached("BEGIN IMMEDIATE");
    for (size_t i = 0; i < batch.size() && batch_status.ok(); ++i) {
      Status sp = db_->ExecCached("SAVEPOINT job");
      if (!sp.ok()) {
        results[i] = sp;
        continue;
      }
      results[i] = RunJob(batch[i].job);
      // When the savepoint cannot be undone or released, the job's rows may be
      // half there: the whole batch fails and rolls back rather than commit them.
      if (!results[i].ok()) {
        if (Status undo = db_->Exec("ROLLBACK TO job"); !undo.ok()) batch_status = undo;
      }
      if (Status release = db_->ExecCached("RELEASE job"); !release.ok() && batch_status.ok()) batch_status = release;
    }
  }
  Status commit = batch_status.ok() ? db_->ExecCached("COMMIT") : batch_status;
  if (!commit.ok() && begin.ok()) {
    // Every job is told `commit`. A failed ROLLBACK (SQLite may have rolled
    // back already, e.g. on a full disk) leaves nothing more to undo: logged.
    if (Status rollback = db_->Exec("ROLLBACK"); !rollback.ok())
      spdlog::warn("store: rollback after '{}': {}", commit.message(), rollback.message());
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (commit.ok()) {
      ++transactions_;
      for (const Status& s : results) committed_ += s.ok() ? 1 : 0;
    }
  }
  for (size_t i = 0; i < batch.size(); ++i) {
    if (!batch[i].done) continue;
    batch[i].done(commit.ok() ? results[i] : commit);
  }
}

}  // namespace gda::store
