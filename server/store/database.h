// A Database is one open SQLite file in WAL mode with foreign keys on. It owns
// the sqlite3 handle; Statement owns one prepared statement, or borrows one of
// the Database's cached statements (PrepareCached) and resets it when done. A
// Database is used by one thread at a time (the store's single writer);
// readers open their own.
#ifndef GDA_SERVER_STORE_DATABASE_H_
#define GDA_SERVER_STORE_DATABASE_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "agent/util/status.h"

struct sqlite3;
struct sqlite3_stmt;

namespace gda::store {

class Statement {
 public:
  Statement(Statement&&) noexcept;
  Statement& operator=(Statement&&) noexcept;
  ~Statement();

  Statement& Bind(int index, int64_t value);
  Statement& Bind(int index, double value);
  Statement& Bind(int index, const std::string& value);
  Statement& BindNull(int index);
  // Advances to the next row: true with a row, false when done; errors land in status().
  bool Step();
  // Runs to completion, for statements without rows.
  Status Run();
  int64_t ColumnInt(int col) const;
  double ColumnDouble(int col) const;
  std::string ColumnText(int col) const;
  bool ColumnIsNull(int col) const;
  bool ColumnIsInteger(int col) const;
  bool ColumnIsReal(int col) const;
  int ColumnCount() const;
  std::string ColumnName(int col) const;
  const Status& status() const { return status_; }

 private:
  friend class Database;
  Statement(sqlite3* db, sqlite3_stmt* stmt, bool* in_use = nullptr) : db_(db), stmt_(stmt), in_use_(in_use) {}
  void Release();  // finalizes an owned statement, resets and hands back a cached one
  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
  bool* in_use_ = nullptr;  // a cached statement's flag in the Database's cache, else null
  Status status_;
};

class Database {
 public:
  // Opens (creating if needed) the file at `path`, in WAL mode, busy timeout 5 s.
  static Result<std::unique_ptr<Database>> Open(const std::string& path);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // Runs one or more statements without results.
  Status Exec(const std::string& sql);
  Result<Statement> Prepare(const std::string& sql);
  // As Prepare, but the compiled statement is kept for the next call with the
  // same text (the hot path's few fixed statements: no SQL parsing per turn).
  // A second Statement of the same text while one is alive is prepared afresh.
  // The Statement must not outlive the Database.
  Result<Statement> PrepareCached(const std::string& sql);
  // One statement without results, through PrepareCached.
  Status ExecCached(const std::string& sql);
  int64_t LastInsertId() const;
  // Rows changed by the last INSERT, UPDATE or DELETE.
  int64_t Changes() const;
  const std::string& path() const { return path_; }
  // Turns SQLite's automatic checkpoint off on this connection: its owner
  // checkpoints (CheckpointPassive) when wal_frames() says the WAL has grown.
  void TakeOverCheckpoints();
  // Frames in the WAL after this connection's last commit (with TakeOverCheckpoints).
  int wal_frames() const { return wal_frames_; }
  // PRAGMA wal_checkpoint(PASSIVE): copies what no reader still needs into the database.
  Status CheckpointPassive();

 private:
  Database(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  struct Cached {
    sqlite3_stmt* stmt = nullptr;
    bool in_use = false;
  };
  sqlite3* db_;
  std::string path_;
  int wal_frames_ = 0;
  std::unordered_map<std::string, Cached> cache_;  // by SQL text; node addresses are stable
};

// A value bound into a statement.
using SqlValue = std::variant<std::nullptr_t, int64_t, double, std::string>;
// Inserts rows of `columns` values each, several rows to a statement: `head`
// is "INSERT INTO t(a, b) VALUES ". Without `cached_rows`, as many rows as
// SQLite binds to a statement, prepared once (an import's thousands); with it,
// at most that many, kept prepared (PrepareCached) for a hot path whose row
// counts repeat (a turn's labels): one statement variant per count.
Status InsertRows(Database& db, const std::string& head, size_t columns, const std::vector<SqlValue>& values,
                  size_t cached_rows = 0);

// Checks the file at `path` before a server opens it: a missing file is a
// fresh start (OK); a 0-byte file with no write-ahead log beside it, or one
// that fails PRAGMA quick_check, is a Corruption whose message names the path,
// what to do, and the newest backup file beside it if there is one.
Status CheckDatabaseFile(const std::string& path);
// The newest file beside `path` whose name starts with its name and says it
// is a copy (".bak", "backup", a date...), not its -wal/-shm/-journal; "" if none.
std::string NewestBackupBeside(const std::string& path);

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_DATABASE_H_
