// `gda backup --data-dir D --out FILE`: a consistent copy of the service's
// database while `gda serve` runs (SQLite's online backup API), and
// `gda restore --data-dir D --from FILE`: puts one back while the server is
// stopped, keeping the database it replaces beside it.
#include <ctime>
#include <iostream>
#include <nlohmann/json.hpp>

#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/store/backup.h"

namespace gda::cli {

class BackupCommand : public Command {
 public:
  std::string Name() const override { return "backup"; }
  std::string Synopsis() const override { return "gda backup --data-dir D --out FILE [--json]"; }
  std::string Summary() const override {
    return "copy the database consistently while gda serve runs (the online backup API)";
  }
  void DefineFlags(FlagSet& flags) override {
    flags.Add("data-dir", &data_dir_, "the service's data dir, holding gda.sqlite3");
    flags.Add("out", &out_, "the backup file to write (must not exist); written whole or not at all");
    flags.Add("json", &json_, "print only a JSON line of figures");
  }
  int Run() override {
    if (out_.empty()) return Fail("give --out FILE");
    store::BackupFigures f;
    Status s = store::BackupDatabase(data_dir_ + "/gda.sqlite3", out_, &f);
    if (!s.ok()) return Fail(s.message());
    if (!json_) std::printf("backup of %s/gda.sqlite3 written to %s: %lld bytes in %.2f s\n", data_dir_.c_str(),
                            out_.c_str(), static_cast<long long>(f.bytes), f.seconds);
    std::cout << nlohmann::json{{"out", out_}, {"pages", f.pages}, {"bytes", f.bytes}, {"seconds", f.seconds}}.dump()
              << "\n";
    return 0;
  }

 private:
  static int Fail(const std::string& m) {
    std::cerr << "gda backup: " << m << "\n";
    return 1;
  }
  std::string data_dir_ = "var", out_;
  bool json_ = false;
};

class RestoreCommand : public Command {
 public:
  std::string Name() const override { return "restore"; }
  std::string Synopsis() const override { return "gda restore --data-dir D --from FILE"; }
  std::string Summary() const override {
    return "put a backup back as the database (gda serve stopped; the replaced one is kept beside it)";
  }
  void DefineFlags(FlagSet& flags) override {
    flags.Add("data-dir", &data_dir_, "the service's data dir, holding gda.sqlite3");
    flags.Add("from", &from_, "a file gda backup wrote");
  }
  int Run() override {
    if (from_.empty()) {
      std::cerr << "gda restore: give --from FILE\n";
      return 1;
    }
    const std::string db = data_dir_ + "/gda.sqlite3";
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", std::gmtime(&now));
    const std::string kept = db + ".before-restore-" + stamp;
    Status s = store::RestoreDatabase(from_, db, kept);
    if (!s.ok()) {
      std::cerr << "gda restore: " << s.message() << "\n";
      return 1;
    }
    std::printf("restored %s from %s; the database it replaced (if any) is %s\n", db.c_str(), from_.c_str(),
                kept.c_str());
    return 0;
  }

 private:
  std::string data_dir_ = "var", from_;
};

GDA_DEFINE_COMMAND_FACTORY(BackupCommand)
GDA_DEFINE_COMMAND_FACTORY(RestoreCommand)

}  // namespace gda::cli
