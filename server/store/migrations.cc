#include "server/store/migrations.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "agent/util/strings.h"

namespace gda::store {

std::string DefaultMigrationsDir() {
  const char* env = std::getenv("GDA_MIGRATIONS_DIR");
  return env ? env : std::string(GDA_SOURCE_DIR) + "/migrations";
}

Result<std::vector<Migration>> ReadMigrations(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<Migration> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::string file = entry.path().filename().string();
    if (entry.path().extension() != ".sql") continue;
    if (file.size() < 9 || file[4] != '_' || !std::all_of(file.begin(), file.begin() + 4, ::isdigit))
      return Status::InvalidArgument(entry.path().string() + ": migration files are named NNNN_name.sql");
    std::ifstream in(entry.path());
    std::stringstream sql;
    sql << in.rdbuf();
    out.push_back({*ParseInt(file.substr(0, 4)), file, sql.str()});
  }
  if (ec) return Status::IoError(dir + ": " + ec.message());
  std::sort(out.begin(), out.end(), [](const Migration& a, const Migration& b) { return a.version < b.version; });
  for (size_t i = 1; i < out.size(); ++i)
    if (out[i].version == out[i - 1].version)
      return Status::InvalidArgument(dir + ": two migrations have version " + std::to_string(out[i].version));
  if (out.empty()) return Status::NotFound(dir + ": no migrations found");
  return out;
}

Status ApplyMigrations(Database& db, const std::vector<Migration>& migrations, int* applied, int* version) {
  GDA_RETURN_IF_ERROR(db.Exec(
      "CREATE TABLE IF NOT EXISTS schema_migrations (version INTEGER PRIMARY KEY, name TEXT NOT NULL, "
      "applied_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')))"));
  int have = 0;
  {  // finalized before any migration runs: an open read makes DROP TABLE fail ("database table is locked")
    auto current = db.Prepare("SELECT COALESCE(MAX(version), 0) FROM schema_migrations");
    if (!current.ok()) return current.status();
    current->Step();
    have = static_cast<int>(current->ColumnInt(0));
  }
  const int known = migrations.empty() ? 0 : migrations.back().version;
  if (have > known) {
    return Status::Unsupported(db.path() + ": the database has schema version " + std::to_string(have) +
                               " but this gda knows only up to " + std::to_string(known) +
                               "; run a newer gda (or point --data-dir at another directory)");
  }
  int count = 0;
  for (const Migration& m : migrations) {
    if (m.version <= have) continue;
    GDA_RETURN_IF_ERROR(db.Exec("BEGIN IMMEDIATE"));
    Status s = db.Exec(m.sql);
    if (s.ok()) {
      auto record = db.Prepare("INSERT INTO schema_migrations(version, name) VALUES (?, ?)");
      s = record.ok() ? record->Bind(1, int64_t{m.version}).Bind(2, m.name).Run() : record.status();
    }
    if (!s.ok()) {
      // SQLite may have rolled back already (a full disk does); a failed
      // ROLLBACK is then worth a mention, never a reason to hide `s`.
      Status rollback = db.Exec("ROLLBACK");
      return Status::IoError("migration " + m.name + " failed: " + s.message() +
                             (rollback.ok() ? "" : " (rollback: " + rollback.message() + ")"));
    }
    GDA_RETURN_IF_ERROR(db.Exec("COMMIT"));
    ++count;
  }
  if (applied) *applied = count;
  if (version) *version = std::max(have, known);
  return Status::Ok();
}

}  // namespace gda::store
