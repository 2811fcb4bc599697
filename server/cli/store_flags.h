// StoreFlags are the flags of the commands that open the service's database
// outside `gda serve` (phase, export): --data-dir and --migrations-dir. Open()
// applies pending migrations, so a phase can be made before the first serve.
#ifndef GDA_SERVER_CLI_STORE_FLAGS_H_
#define GDA_SERVER_CLI_STORE_FLAGS_H_

#include <filesystem>
#include <memory>
#include <string>

#include "server/cli/flags.h"
#include "server/store/database.h"
#include "server/store/migrations.h"

namespace gda::cli {

struct StoreFlags {
  std::string data_dir = "var";
  std::string migrations_dir = store::DefaultMigrationsDir();

  void Define(FlagSet& flags) {
    flags.Add("data-dir", &data_dir, "the service's data dir, holding gda.sqlite3");
    flags.Add("migrations-dir", &migrations_dir, "schema migrations NNNN_name.sql (env GDA_MIGRATIONS_DIR)");
  }
  Result<std::unique_ptr<store::Database>> Open() const {
    std::error_code ec;
    std::filesystem::create_directories(data_dir, ec);
    if (ec) return Status::IoError("cannot create --data-dir " + data_dir + ": " + ec.message());
    auto db = store::Database::Open(data_dir + "/gda.sqlite3");
    if (!db.ok()) return db.status();
    auto migrations = store::ReadMigrations(migrations_dir);
    if (!migrations.ok()) return migrations.status();
    GDA_RETURN_IF_ERROR(store::ApplyMigrations(**db, *migrations));
    return db;
  }
};

}  // namespace gda::cli

#endif  // GDA_SERVER_CLI_STORE_FLAGS_H_
