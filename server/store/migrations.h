// Applies the schema migrations (migrations/NNNN_name.sql) to a database in
// order, each in its own transaction, and records them in schema_migrations.
// A database that has a migration this binary does not know is refused.
#ifndef GDA_SERVER_STORE_MIGRATIONS_H_
#define GDA_SERVER_STORE_MIGRATIONS_H_

#include <string>
#include <vector>

#include "agent/util/status.h"
#include "server/store/database.h"

namespace gda::store {

struct Migration {
  int version = 0;   // NNNN
  std::string name;  // file name
  std::string sql;
};

// Reads every NNNN_name.sql in `dir`, sorted by version; versions must be unique.
Result<std::vector<Migration>> ReadMigrations(const std::string& dir);

// Applies the migrations `db` lacks. On success `*applied` (if given) counts
// them and `*version` (if given) is the schema version afterwards.
Status ApplyMigrations(Database& db, const std::vector<Migration>& migrations, int* applied = nullptr,
                       int* version = nullptr);

// The project's migrations folder (env GDA_MIGRATIONS_DIR, else the source tree's).
std::string DefaultMigrationsDir();

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_MIGRATIONS_H_
