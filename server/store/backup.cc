#include "server/store/backup.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace gda::store {
namespace {

struct Closer {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
using Handle = std::unique_ptr<sqlite3, Closer>;

Result<Handle> OpenRaw(const std::string& path, int flags) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  Handle h(db);
  if (rc != SQLITE_OK) return Status::IoError(path + ": cannot open: " + (db ? sqlite3_errmsg(db) : "out of memory"));
  return h;
}

Status Exec(sqlite3* db, const std::string& sql, const std::string& what) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) == SQLITE_OK) return Status::Ok();
  std::string msg = err ? err : sqlite3_errmsg(db);
  sqlite3_free(err);
  return Status::IoError(what + ": " + msg);
}

// The first row's first column of `sql` as text; an error names `path`.
Result<std::string> QueryText(sqlite3* db, const std::string& sql, const std::string& path) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK)
    return Status::Corruption(path + ": " + sqlite3_errmsg(db));
  std::string out;
  const int rc = sqlite3_step(stmt);
  if (rc == SQLITE_ROW && sqlite3_column_text(stmt, 0))
    out = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
  std::string err = rc == SQLITE_ROW || rc == SQLITE_DONE ? "" : sqlite3_errmsg(db);
  sqlite3_finalize(stmt);
  if (!err.empty()) return Status::Corruption(path + ": " + err);
  return out;
}

// Copies every page of `from` into `to` in one step (a consistent picture of `from`).
Status CopyPages(sqlite3* from, sqlite3* to, const std::string& what, BackupFigures* figures) {
  sqlite3_backup* b = sqlite3_backup_init(to, "main", from, "main");
  if (!b) return Status::IoError(what + ": " + sqlite3_errmsg(to));
  const int rc = sqlite3_backup_step(b, -1);
  if (figures) figures->pages = sqlite3_backup_pagecount(b);
  sqlite3_backup_finish(b);
  if (rc != SQLITE_DONE) return Status::IoError(what + ": " + sqlite3_errstr(rc));
  return Status::Ok();
}

// The same from a live database, in chunks of kChunkPages, each flushed to
// disk (fdatasync on `to_path`) before the next: the server's commits never
// queue behind one writeback of the whole copy. `from` holds one read
// transaction throughout, so in WAL mode the writer goes on, the picture
// stays that of one commit, and the backup never restarts.
Status CopyLivePages(sqlite3* from, sqlite3* to, const std::string& to_path, const std::string& what,
                     BackupFigures* figures) {
  constexpr int kChunkPages = 4096;  // 16 MiB of 4 KiB pages
  GDA_RETURN_IF_ERROR(Exec(from, "BEGIN; SELECT COUNT(*) FROM sqlite_master", what));
  sqlite3_backup* b = sqlite3_backup_init(to, "main", from, "main");
  if (!b) {
    (void)Exec(from, "COMMIT", what);
    return Status::IoError(what + ": " + sqlite3_errmsg(to));
  }
  const int fd = ::open(to_path.c_str(), O_RDONLY | O_CLOEXEC);
  int rc = SQLITE_OK;
  while ((rc = sqlite3_backup_step(b, kChunkPages)) == SQLITE_OK) {
    if (fd >= 0) ::fdatasync(fd);
  }
  if (figures) figures->pages = sqlite3_backup_pagecount(b);
  sqlite3_backup_finish(b);
  if (fd >= 0) ::close(fd);
  (void)Exec(from, "COMMIT", what);  // ends the read transaction; nothing to commit
  if (rc != SQLITE_DONE) return Status::IoError(what + ": " + sqlite3_errstr(rc));
  return Status::Ok();
}

// A copy is usable when it passes quick_check and holds gda's migrations table.
Status CheckCopy(sqlite3* db, const std::string& path) {
  auto check = QueryText(db, "PRAGMA quick_check", path);
  if (!check.ok()) return check.status();
  if (*check != "ok") return Status::Corruption(path + " is damaged (PRAGMA quick_check: " + *check + ")");
  auto tables = QueryText(db, "SELECT COUNT(*) FROM sqlite_master WHERE name = 'schema_migrations'", path);
  if (!tables.ok()) return tables.status();
  if (*tables != "1") return Status::InvalidArgument(path + " is not a gda database (no schema_migrations table)");
  return Status::Ok();
}

}  // namespace

Status BackupDatabase(const std::string& db_path, const std::string& out_path, BackupFigures* figures) {
  namespace fs = std::filesystem;
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  if (!fs::exists(db_path, ec)) return Status::NotFound(db_path + ": no database to back up");
  if (fs::exists(out_path, ec)) return Status::InvalidArgument(out_path + " exists; a backup never overwrites a file");
  auto src = OpenRaw(db_path, SQLITE_OPEN_READONLY);
  if (!src.ok()) return src.status();
  sqlite3_busy_timeout(src->get(), 5000);
  const std::string tmp = out_path + ".partial-" + std::to_string(::getpid());
  Status s = [&]() -> Status {
    auto dst = OpenRaw(tmp, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    if (!dst.ok()) return dst.status();
    GDA_RETURN_IF_ERROR(CopyLivePages(src->get(), dst->get(), tmp, "backup of " + db_path, figures));
    // A self-contained file: no -wal beside the copy.
    GDA_RETURN_IF_ERROR(Exec(dst->get(), "PRAGMA journal_mode=DELETE", tmp));
    return CheckCopy(dst->get(), tmp);
  }();
  if (s.ok()) {
    // fsync before the rename, so the name never points at unwritten pages.
    if (FILE* f = std::fopen(tmp.c_str(), "rb")) {
      ::fsync(fileno(f));
      std::fclose(f);
    }
    fs::rename(tmp, out_path, ec);
    if (ec) s = Status::IoError("cannot rename " + tmp + " to " + out_path + ": " + ec.message());
  }
  if (!s.ok()) {
    fs::remove(tmp, ec);
    fs::remove(tmp + "-journal", ec);
    return s;
  }
  if (figures) {
    figures->bytes = static_cast<int64_t>(fs::file_size(out_path, ec));
    figures->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return Status::Ok();
}

Status RestoreDatabase(const std::string& backup_path, const std::string& db_path, const std::string& kept_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(backup_path, ec)) return Status::NotFound(backup_path + ": no such backup");
  auto src = OpenRaw(backup_path, SQLITE_OPEN_READONLY);
  if (!src.ok()) return src.status();
  GDA_RETURN_IF_ERROR(CheckCopy(src->get(), backup_path));
  const bool existed = fs::exists(db_path, ec);
  if (existed && fs::exists(kept_path, ec))
    return Status::InvalidArgument(kept_path + " exists; it would hold the database being replaced");
  auto live = OpenRaw(db_path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (!live.ok()) return live.status();
  // Exclusive locking mode in WAL takes the file lock every open connection
  // shares: it fails at once while a gda serve (or any reader) has it open.
  GDA_RETURN_IF_ERROR(Exec(live->get(), "PRAGMA locking_mode=EXCLUSIVE", db_path));
  if (!Exec(live->get(), "BEGIN EXCLUSIVE; COMMIT", db_path).ok())
    return Status::IoError(db_path + " is in use (is gda serve running?); stop it, then restore");
  if (existed) {
    auto kept = OpenRaw(kept_path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    if (!kept.ok()) return kept.status();
    GDA_RETURN_IF_ERROR(CopyPages(live->get(), kept->get(), "copy of " + db_path + " to " + kept_path, nullptr));
    GDA_RETURN_IF_ERROR(Exec(kept->get(), "PRAGMA journal_mode=DELETE", kept_path));
  }
  GDA_RETURN_IF_ERROR(CopyPages(src->get(), live->get(), "restore of " + backup_path + " into " + db_path, nullptr));
  return CheckCopy(live->get(), db_path);
}

}  // namespace gda::store
