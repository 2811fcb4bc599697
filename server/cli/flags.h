// A FlagSet declares the flags of one subcommand, parses them and writes their
// --help. Values come from defaults, then a --config FILE.json (keys are flag
// names without dashes), then the command line, which wins. Not thread-safe.
#ifndef GDA_SERVER_CLI_FLAGS_H_
#define GDA_SERVER_CLI_FLAGS_H_

#include <string>
#include <variant>
#include <vector>

#include "agent/util/status.h"

namespace gda::cli {

class FlagSet {
 public:
  // `usage` is the synopsis line, e.g. "gda world [--json]".
  explicit FlagSet(std::string usage, std::string summary);

  void Add(const std::string& name, std::string* value, const std::string& help);
  void Add(const std::string& name, int* value, const std::string& help);
  void Add(const std::string& name, double* value, const std::string& help);
  void Add(const std::string& name, bool* value, const std::string& help);
  void Add(const std::string& name, std::vector<std::string>* value, const std::string& help);  // repeatable
  // A positional argument, in declaration order.
  void AddPositional(const std::string& name, std::string* value, const std::string& help, bool required = true);

  // Parses `args` (without the program and subcommand names). On error the
  // Status says which flag and why; --help sets help_requested().
  Status Parse(const std::vector<std::string>& args);
  bool help_requested() const { return help_requested_; }
  const std::string& log_level() const { return log_level_; }
  std::string Help() const;

 private:
  using Target = std::variant<std::string*, int*, double*, bool*, std::vector<std::string>*>;
  struct Flag {
    std::string name;
    Target target;
    std::string help;
    std::string default_text;
  };
  struct Positional {
    std::string name;
    std::string* value;
    std::string help;
    bool required;
  };
  Flag* Find(const std::string& name);
  Status Set(Flag& flag, const std::string& text);
  Status ApplyConfig(const std::string& path);

  std::string usage_, summary_;
  std::vector<Flag> flags_;
  std::vector<Positional> positionals_;
  std::string config_path_;
  std::string log_level_;
  bool help_requested_ = false;
};

}  // namespace gda::cli

#endif  // GDA_SERVER_CLI_FLAGS_H_
