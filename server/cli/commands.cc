#include "server/cli/commands.h"

namespace gda::cli {

// Declares the factory at block scope (it is defined in <name>_command.cc) and adds it.
#define GDA_REGISTER(Type)            \
  extern std::unique_ptr<Command> Make##Type(); \
  all.push_back(Make##Type())

std::vector<std::unique_ptr<Command>> AllCommands() {
  std::vector<std::unique_ptr<Command>> all;
  // One line per subcommand, in the order `gda --help` lists them.
  GDA_REGISTER(ServeCommand);
  GDA_REGISTER(WorldCommand);
  GDA_REGISTER(GroundCommand);
  GDA_REGISTER(SnapshotCommand);
  GDA_REGISTER(ChatCommand);
  GDA_REGISTER(SimulateCommand);
  GDA_REGISTER(CalibrateWorkersCommand);
  GDA_REGISTER(PhaseCommand);
  GDA_REGISTER(ExportCommand);
  GDA_REGISTER(ReportCommand);
  GDA_REGISTER(ApproveCommand);
  GDA_REGISTER(ImportStudyCommand);
  GDA_REGISTER(EvalPerceptionCommand);
  GDA_REGISTER(EvalParserCommand);
  GDA_REGISTER(ParseCommand);
  GDA_REGISTER(SimilarCommand);
  GDA_REGISTER(TrainParserCommand);
  GDA_REGISTER(RetrainCommand);
  GDA_REGISTER(BackupCommand);
  GDA_REGISTER(RestoreCommand);
  return all;
}

}  // namespace gda::cli
