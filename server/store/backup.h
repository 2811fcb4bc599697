// Backups of the service's database while it runs. BackupDatabase copies a
// live SQLite file through SQLite's online backup API, in chunks flushed as
// they go, inside one read transaction: in WAL mode the server's writer goes
// on meanwhile, and the copy is the database as of one commit. RestoreDatabase puts such a copy back
// while no other process has the database open, keeping the file it replaces.
// Both are blocking calls for offline jobs (gda backup / gda restore).
#ifndef GDA_SERVER_STORE_BACKUP_H_
#define GDA_SERVER_STORE_BACKUP_H_

#include <cstdint>
#include <string>

#include "agent/util/status.h"

namespace gda::store {

struct BackupFigures {
  int64_t pages = 0;
  int64_t bytes = 0;
  double seconds = 0;
};

// Copies the database at `db_path` to `out_path`, written beside it under a
// temporary name, checked (PRAGMA quick_check) and renamed into place, so a
// crash never leaves a partial file at `out_path`. Refuses an existing
// `out_path` and a missing source. Fills `figures` when given.
Status BackupDatabase(const std::string& db_path, const std::string& out_path, BackupFigures* figures = nullptr);

// Replaces the database at `db_path` with the backup at `backup_path` after
// checking the backup (quick_check, a gda schema). The replaced database is
// first copied to `kept_path` (unless it does not exist), so nothing is lost.
// Fails with Busy-like IoError, changing nothing, when another connection
// (a running gda serve) holds the database open.
Status RestoreDatabase(const std::string& backup_path, const std::string& db_path, const std::string& kept_path);

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_BACKUP_H_
