// A Store for tests (LevelDB's fault-injecting Env): jobs run on a real Store
// until FailNext(n); then the next n jobs fail with an IoError that carries
// SQLite-like text, without touching the database, so that a test sees both
// the failure path and that such text never reaches a client. Thread-safe.
#ifndef GDA_TESTS_SERVER_HIT_FAULTY_STORE_H_
#define GDA_TESTS_SERVER_HIT_FAULTY_STORE_H_

#include <atomic>
#include <utility>

#include "server/store/store.h"

namespace gda::testing {

class FaultyStore : public store::Store {
 public:
  explicit FaultyStore(store::Store& real) : real_(real) {}

  void FailNext(int n) { failures_ = n; }
  static Status Failure() { return Status::IoError("sqlite3_step: disk I/O error (injected)"); }

  void Submit(Job job, Done done) override {
    if (!TakeFailure()) return real_.Submit(std::move(job), std::move(done));
    if (done) done(Failure());
  }
  Status Run(Job job) override { return TakeFailure() ? Failure() : real_.Run(std::move(job)); }

 private:
  bool TakeFailure() {
    int n = failures_.load();
    while (n > 0)
      if (failures_.compare_exchange_weak(n, n - 1)) return true;
    return false;
  }

  store::Store& real_;
  std::atomic<int> failures_{0};
};

}  // namespace gda::testing

#endif  // GDA_TESTS_SERVER_HIT_FAULTY_STORE_H_
