// Helpers for registering subcommands. A command's .cc ends with
// GDA_DEFINE_COMMAND_FACTORY(TypeName); commands.cc lists it with one
// GDA_REGISTER(TypeName) line.
#ifndef GDA_SERVER_CLI_COMMANDS_H_
#define GDA_SERVER_CLI_COMMANDS_H_

#include <memory>

#include "server/cli/command.h"

#define GDA_DEFINE_COMMAND_FACTORY(Type) \
  std::unique_ptr<Command> Make##Type() { return std::make_unique<Type>(); }

#endif  // GDA_SERVER_CLI_COMMANDS_H_
