// A Command is one `gda` subcommand: it declares its flags, then runs once with
// them parsed. Adding a subcommand is one class (server/cli/<name>_command.cc)
// plus one registration line in commands.cc.
#ifndef GDA_SERVER_CLI_COMMAND_H_
#define GDA_SERVER_CLI_COMMAND_H_

#include <memory>
#include <string>
#include <vector>

#include "server/cli/flags.h"

namespace gda::cli {

class Command {
 public:
  virtual ~Command() = default;
  virtual std::string Name() const = 0;     // e.g. "world"
  virtual std::string Synopsis() const = 0; // e.g. "gda world [--json]"
  virtual std::string Summary() const = 0;  // one line for `gda --help`
  // Declares flags whose values land in the command's members.
  virtual void DefineFlags(FlagSet& flags) = 0;
  // Runs with parsed flags; returns the process exit status.
  virtual int Run() = 0;
};

// Every subcommand, in the order `gda --help` lists them (commands.cc).
std::vector<std::unique_ptr<Command>> AllCommands();

}  // namespace gda::cli

#endif  // GDA_SERVER_CLI_COMMAND_H_
