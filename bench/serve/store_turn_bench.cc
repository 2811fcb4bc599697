// The store's part of a turn alone: one transaction as InsertTurn makes it
// (a 1.5 KB turn row, the dialog row's update, three concept labels every
// third turn) on the real schema, 2,000 open dialogs, with the writer's
// checkpoint every 1,000 WAL frames. BM_TurnTransaction/0/1 opens the database
// with SQLite's default VFS, /1/1 with the store's (wal_write_buffer.h), so the
// two can be set side by side; /1/0 leaves the dialog row's update out, to show
// what it costs. The third argument is the turns a transaction holds: /1/1/1 is
// the server's one transaction a turn, /1/1/16..256 what a store that gathers
// many sessions' turns into one transaction would pay a turn. Counter: process
// CPU per turn.
// usage: gda_bench_store_turn [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <sqlite3.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <random>
#include <vector>

#include "server/store/database.h"
#include "server/store/migrations.h"
#include "server/store/wal_write_buffer.h"

using namespace gda;

namespace {

double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

constexpr int kDialogs = 2000;

// A migrated database with one assignment and kDialogs open dialogs.
std::string MakeDatabase(const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "gda.sqlite3").string();
  auto db = store::Database::Open(path);
  auto migrations = store::ReadMigrations(store::DefaultMigrationsDir());
  if (!db.ok() || !migrations.ok() || !store::ApplyMigrations(**db, *migrations).ok()) return "";
  Status rows = (*db)->Exec(
      "INSERT INTO phases(name, shape, split, nearby, conditions) VALUES ('p', 'paper', 'train', '[]', '[]');"
      "INSERT INTO workers(id) VALUES ('w');"
      "INSERT INTO assignments(assignment_id, worker_id, phase, mode, condition, snapshot_id, seed) "
      "VALUES ('a', 'w', 'p', 'mturk', 'c', 's', 1);"
      "WITH RECURSIVE n(i) AS (SELECT 0 UNION ALL SELECT i + 1 FROM n WHERE i + 1 < 2000) "
      "INSERT INTO dialogs(assignment, position, task_type, task, status, state) "
      "SELECT 1, i, 'walking', '{}', 'open', printf('%.3000c', 's') FROM n");
  return rows.ok() ? path : "";
}

sqlite3_stmt* Prepare(sqlite3* db, const char* sql) {
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, &st, nullptr);
  return st;
}

int Checkpoints(void* frames, sqlite3*, const char*, int n) {
  *static_cast<int*>(frames) = n;
  return SQLITE_OK;
}

void BM_TurnTransaction(benchmark::State& state) {
  const std::string path = MakeDatabase(std::filesystem::temp_directory_path() / "gda_bench_store_turn");
  if (path.empty()) return state.SkipWithError("cannot make the database");
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, state.range(0) ? store::WalWriteBufferVfs() : nullptr);
  sqlite3_exec(db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON;", nullptr, nullptr,
               nullptr);
  int frames = 0;
  sqlite3_wal_hook(db, Checkpoints, &frames);
  sqlite3_stmt* begin = Prepare(db, "BEGIN IMMEDIATE");
  sqlite3_stmt* commit = Prepare(db, "COMMIT");
  sqlite3_stmt* turn = Prepare(db, "INSERT INTO turns(dialog, turn, input, output, record, received_at) "
                                   "VALUES (?, ?, '{\"kind\":\"text\"}', ?, ?, '2026-01-01T00:00:00.000Z')");
  sqlite3_stmt* dialog = Prepare(db, "UPDATE dialogs SET turns = ?, status = 'open' WHERE id = ?");
  sqlite3_stmt* label = Prepare(db, "INSERT INTO concept_labels(turn, predicate, oidx, label) VALUES (?, 'red', ?, 1)");
  const std::string output(200, 'o'), record(1300, 'r');
  std::vector<int> turns(kDialogs, 0);
  std::mt19937 rng(1);
  int64_t n = 0;
  const double cpu0 = CpuSeconds();
  auto run = [](sqlite3_stmt* st) {
    sqlite3_step(st);
    sqlite3_reset(st);
  };
  for (auto _ : state) {
    const int d = static_cast<int>(rng() % kDialogs);
    const int64_t batch = state.range(2);
    if (n % batch == 0) run(begin);
    sqlite3_bind_int64(turn, 1, d + 1);
    sqlite3_bind_int64(turn, 2, turns[d]);
    sqlite3_bind_text(turn, 3, output.data(), static_cast<int>(output.size()), SQLITE_STATIC);
    sqlite3_bind_text(turn, 4, record.data(), static_cast<int>(record.size()), SQLITE_STATIC);
    run(turn);
    const int64_t id = sqlite3_last_insert_rowid(db);
    ++turns[d];
    if (state.range(1)) {
      sqlite3_bind_int64(dialog, 1, turns[d]);
      sqlite3_bind_int64(dialog, 2, d + 1);
      run(dialog);
    }
    for (int l = 0; n % 3 == 0 && l < 3; ++l) {
      sqlite3_bind_int64(label, 1, id);
      sqlite3_bind_int64(label, 2, l);
      run(label);
    }
    if ((n + 1) % batch == 0) {
      if (sqlite3_step(commit) != SQLITE_DONE) return state.SkipWithError("commit failed");
      sqlite3_reset(commit);
    }
    if ((n + 1) % batch == 0 && frames >= 1000) sqlite3_wal_checkpoint_v2(db, nullptr, SQLITE_CHECKPOINT_PASSIVE, nullptr, nullptr);
    ++n;
  }
  state.counters["cpu_us_per_turn"] = (CpuSeconds() - cpu0) * 1e6 / std::max<int64_t>(1, n);
  for (sqlite3_stmt* st : {begin, commit, turn, dialog, label}) sqlite3_finalize(st);
  sqlite3_close(db);
}
BENCHMARK(BM_TurnTransaction)->Args({0, 1, 1})->Args({1, 1, 1})->Args({1, 0, 1})->Args({1, 1, 16})->Args({1, 1, 64})->Args({1, 1, 256})->Iterations(30720)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
