// The gda command: dispatches to one subcommand (see commands.cc).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "server/cli/command.h"

namespace {

void PrintUsage(const std::vector<std::unique_ptr<gda::cli::Command>>& commands) {
  std::cout << "gda — a grounded dialog agent for crowd workers and robots\n\n"
               "usage: gda COMMAND [FLAGS]\n\ncommands:\n";
  for (const auto& c : commands) {
    std::string name = c->Name();
    std::cout << "  " << name << std::string(name.size() < 18 ? 18 - name.size() : 1, ' ') << c->Summary() << "\n";
  }
  std::cout << "\n`gda COMMAND --help` lists a command's flags. Every command takes --config FILE.json\n"
               "and --log-level LEVEL (or the environment variable GDA_LOG_LEVEL).\n";
}

}  // namespace

int main(int argc, char** argv) {
  auto commands = gda::cli::AllCommands();
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
      std::string(argv[1]) == "help") {
    PrintUsage(commands);
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  for (auto& command : commands) {
    if (command->Name() != name) continue;
    gda::cli::FlagSet flags(command->Synopsis(), command->Summary());
    command->DefineFlags(flags);
    gda::Status status = flags.Parse(std::vector<std::string>(argv + 2, argv + argc));
    if (!status.ok()) {
      std::cerr << "gda " << name << ": " << status.message() << "\n";
      return 2;
    }
    if (flags.help_requested()) {
      std::cout << flags.Help();
      return 0;
    }
    auto level = spdlog::level::from_str(flags.log_level());
    if (level == spdlog::level::off && flags.log_level() != "off") {
      std::cerr << "gda " << name << ": unknown --log-level '" << flags.log_level() << "'\n";
      return 2;
    }
    spdlog::set_level(level);
    // Logs go to stderr so that stdout carries only a command's output.
    spdlog::set_default_logger(spdlog::stderr_color_mt("gda"));
    spdlog::set_level(level);
    try {
      return command->Run();
    } catch (const std::exception& e) {
      // A process boundary: an unexpected exception is a bug, reported, not a crash dump.
      spdlog::critical("gda {}: internal error: {}", name, e.what());
      return 70;
    }
  }
  std::cerr << "gda: unknown command '" << name << "' (see gda --help)\n";
  return 2;
}
