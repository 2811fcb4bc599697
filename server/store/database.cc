#include "server/store/database.h"

#include <sqlite3.h>

#include <algorithm>
#include <filesystem>

#include "server/store/wal_write_buffer.h"

namespace gda::store {

Statement::Statement(Statement&& o) noexcept
    : db_(o.db_), stmt_(o.stmt_), in_use_(o.in_use_), status_(std::move(o.status_)) {
  o.stmt_ = nullptr;
  o.in_use_ = nullptr;
}
Statement& Statement::operator=(Statement&& o) noexcept {
  if (this != &o) {
    Release();
    db_ = o.db_;
    stmt_ = o.stmt_;
    in_use_ = o.in_use_;
    status_ = std::move(o.status_);
    o.stmt_ = nullptr;
    o.in_use_ = nullptr;
  }
  return *this;
}
Statement::~Statement() { Release(); }

void Statement::Release() {
  if (!stmt_) return;
  if (in_use_) {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
    *in_use_ = false;
  } else {
    sqlite3_finalize(stmt_);
  }
  stmt_ = nullptr;
  in_use_ = nullptr;
}

Statement& Statement::Bind(int i, int64_t v) {
  sqlite3_bind_int64(stmt_, i, v);
  return *this;
}
Statement& Statement::Bind(int i, double v) {
  sqlite3_bind_double(stmt_, i, v);
  return *this;
}
Statement& Statement::Bind(int i, const std::string& v) {
  sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  return *this;
}
Statement& Statement::BindNull(int i) {
  sqlite3_bind_null(stmt_, i);
  return *this;
}

bool Statement::Step() {
  int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc != SQLITE_DONE) status_ = Status::IoError(std::string("sqlite: ") + sqlite3_errmsg(db_));
  return false;
}

Status Statement::Run() {
  while (Step()) {
  }
  return status_;
}

int64_t Statement::ColumnInt(int c) const { return sqlite3_column_int64(stmt_, c); }
double Statement::ColumnDouble(int c) const { return sqlite3_column_double(stmt_, c); }
std::string Statement::ColumnText(int c) const {
  const unsigned char* t = sqlite3_column_text(stmt_, c);
  return t ? std::string(reinterpret_cast<const char*>(t), sqlite3_column_bytes(stmt_, c)) : std::string();
}
bool Statement::ColumnIsNull(int c) const { return sqlite3_column_type(stmt_, c) == SQLITE_NULL; }
bool Statement::ColumnIsInteger(int c) const { return sqlite3_column_type(stmt_, c) == SQLITE_INTEGER; }
bool Statement::ColumnIsReal(int c) const { return sqlite3_column_type(stmt_, c) == SQLITE_FLOAT; }
int Statement::ColumnCount() const { return sqlite3_column_count(stmt_); }
std::string Statement::ColumnName(int c) const {
  const char* n = sqlite3_column_name(stmt_, c);
  return n ? n : "";
}

namespace {
// At the program's start, before SQLite's first use (afterwards the call
// fails and changes nothing): no bulk of page cache for a new cache. SQLite
// gives each page cache 20 pages at once (~86 KB, every page's header
// written), and a statement that builds a temporary b-tree (an IN list, a
// sort) makes and frees a cache on every run; pages come one at a time instead.
[[maybe_unused]] const int kNoPageCacheBulk = sqlite3_config(SQLITE_CONFIG_PAGECACHE, nullptr, 0, 0);
}  // namespace

Result<std::unique_ptr<Database>> Database::Open(const std::string& path) {
  sqlite3* db = nullptr;
  // The WAL's writes gathered, one system call a commit (wal_write_buffer.h).
  int rc = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                           WalWriteBufferVfs());
  if (rc != SQLITE_OK) {
    std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    return Status::IoError(path + ": cannot open database: " + msg);
  }
  std::unique_ptr<Database> out(new Database(db, path));
  sqlite3_busy_timeout(db, 5000);
  // WAL keeps readers off the writer's back; synchronous=NORMAL in WAL mode loses
  // no committed transaction on a process crash (only, at worst, on power loss).
  Status s = out->Exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON;");
  if (!s.ok()) return Status::IoError(path + ": " + s.message());
  return out;
}

Database::~Database() {
  for (auto& [sql, cached] : cache_) sqlite3_finalize(cached.stmt);
  sqlite3_close(db_);
}

Status Database::Exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    return Status::IoError("sqlite: " + msg);
  }
  return Status::Ok();
}

Result<Statement> Database::Prepare(const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()), &stmt, nullptr) != SQLITE_OK)
    return Status::InvalidArgument(std::string("sqlite: ") + sqlite3_errmsg(db_) + " in: " + sql);
  return Statement(db_, stmt);
}

Result<Statement> Database::PrepareCached(const std::string& sql) {
  auto it = cache_.find(sql);
  if (it == cache_.end()) {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v3(db_, sql.c_str(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT, &stmt, nullptr) !=
        SQLITE_OK)
      return Status::InvalidArgument(std::string("sqlite: ") + sqlite3_errmsg(db_) + " in: " + sql);
    it = cache_.emplace(sql, Cached{stmt, false}).first;
  }
  if (it->second.in_use) return Prepare(sql);
  it->second.in_use = true;
  return Statement(db_, it->second.stmt, &it->second.in_use);
}

Status Database::ExecCached(const std::string& sql) {
  auto st = PrepareCached(sql);
  if (!st.ok()) return st.status();
  return st->Run();
}

int64_t Database::LastInsertId() const { return sqlite3_last_insert_rowid(db_); }
void Database::TakeOverCheckpoints() {
  sqlite3_wal_hook(
      db_,
      [](void* frames, sqlite3*, const char*, int n) {
        *static_cast<int*>(frames) = n;
        return SQLITE_OK;
      },
      &wal_frames_);
}

Status Database::CheckpointPassive() {
  if (sqlite3_wal_checkpoint_v2(db_, nullptr, SQLITE_CHECKPOINT_PASSIVE, nullptr, nullptr) != SQLITE_OK)
    return Status::IoError(path_ + ": checkpoint: " + sqlite3_errmsg(db_));
  return Status::Ok();
}

int64_t Database::Changes() const { return sqlite3_changes64(db_); }

std::string NewestBackupBeside(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const std::string name = p.filename().string();
  std::error_code ec;
  std::string best;
  fs::file_time_type best_time{};
  for (const auto& entry : fs::directory_iterator(p.parent_path().empty() ? "." : p.parent_path(), ec)) {
    const std::string other = entry.path().filename().string();
    if (other == name || other.compare(0, name.size(), name) != 0 || !entry.is_regular_file(ec)) continue;
    const std::string suffix = other.substr(name.size());
    if (suffix == "-wal" || suffix == "-shm" || suffix == "-journal") continue;
    auto t = entry.last_write_time(ec);
    if (!ec && (best.empty() || t > best_time)) {
      best = entry.path().string();
      best_time = t;
    }
  }
  return best;
}

Status InsertRows(Database& db, const std::string& head, size_t columns, const std::vector<SqlValue>& values,
                  size_t cached_rows) {
  const size_t rows = values.size() / columns;
  const size_t chunk = cached_rows > 0 ? cached_rows : std::max<size_t>(1, 900 / columns);  // under SQLite's bound-parameter limit
  std::string row = "(";
  for (size_t c = 0; c < columns; ++c) row += c ? ", ?" : "?";
  row += ")";
  for (size_t first = 0; first < rows; first += chunk) {
    const size_t n = std::min(chunk, rows - first);
    std::string sql = head;
    for (size_t r = 0; r < n; ++r) sql += (r ? ", " : "") + row;
    auto st = cached_rows > 0 ? db.PrepareCached(sql) : db.Prepare(sql);
    if (!st.ok()) return st.status();
    for (size_t i = 0; i < n * columns; ++i) {
      const SqlValue& v = values[first * columns + i];
      const int at = static_cast<int>(i + 1);
      if (std::holds_alternative<std::nullptr_t>(v)) st->BindNull(at);
      else if (auto* x = std::get_if<int64_t>(&v)) st->Bind(at, *x);
      else if (auto* d = std::get_if<double>(&v)) st->Bind(at, *d);
      else st->Bind(at, std::get<std::string>(v));
    }
    GDA_RETURN_IF_ERROR(st->Run());
  }
  return Status::Ok();
}

Status CheckDatabaseFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) return Status::Ok();
  const std::string backup = NewestBackupBeside(path);
  const std::string restore =
      backup.empty() ? " (no backup file beside it)" : "; the newest backup beside it is " + backup;
  const auto size = fs::file_size(path, ec);
  std::error_code wal_ec;
  const auto wal = fs::file_size(path + "-wal", wal_ec);
  // In WAL mode a young database can have an empty main file and everything
  // in its -wal; only both empty means nothing was ever stored.
  if (!ec && size == 0 && (wal_ec || wal == 0))
    return Status::Corruption(path + " is empty (0 bytes); refusing to start on it as if fresh, which would give "
                              "workers who already took part a new HIT: restore it" + restore +
                              ", or delete it if this really is a new install");
  sqlite3* db = nullptr;
  std::string problem;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    problem = db ? sqlite3_errmsg(db) : "out of memory";
  } else {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db, "PRAGMA quick_check", -1, &stmt, nullptr) != SQLITE_OK) {
      problem = sqlite3_errmsg(db);
    } else {
      int rc = sqlite3_step(stmt);
      if (rc == SQLITE_ROW) {
        const unsigned char* t = sqlite3_column_text(stmt, 0);
        std::string first = t ? reinterpret_cast<const char*>(t) : "";
        if (first != "ok") problem = "PRAGMA quick_check: " + first;
      } else {
        problem = sqlite3_errmsg(db);
      }
    }
    sqlite3_finalize(stmt);
  }
  sqlite3_close(db);
  if (problem.empty()) return Status::Ok();
  return Status::Corruption(path + " is damaged (" + problem + "); refusing to start: restore it" + restore);
}

}  // namespace gda::store
