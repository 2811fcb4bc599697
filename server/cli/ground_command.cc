// `gda ground "utterance"`: parses an utterance, grounds each parse in the
// office and the objects, and prints the top denotations with confidences.
#include <iostream>

#include "agent/dialog/understanding.h"
#include "agent/util/strings.h"
#include "server/cli/agent_flags.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"

namespace gda::cli {

class GroundCommand : public Command {
 public:
  std::string Name() const override { return "ground"; }
  std::string Synopsis() const override { return "gda ground \"utterance\" [--json] [--k N] [--model DIR]"; }
  std::string Summary() const override { return "parse and ground an utterance, print denotations with confidences"; }
  void DefineFlags(FlagSet& flags) override {
    flags.AddPositional("UTTERANCE", &utterance_, "what a worker said, e.g. \"go to walter 's office\"");
    flags.Add("k", &k_, "parses to ground");
    flags.Add("top", &top_, "denotations printed per parse");
    flags.Add("json", &json_, "print JSON");
    agent_.Define(flags);
  }
  int Run() override {
    auto model = agent_.Load();
    if (!model.ok()) return 1;
    const dialog::AgentModel& m = **model;
    grounding::Grounder grounder(&m.kb(), &m.lexicon().ontology(), grounding::GroundingOptions{m.config().items},
                                 [&m](const std::string& p, int o) { return m.concepts().Confidence(p, o); });
    dialog::UnderstandingOptions options;
    options.k = k_;
    dialog::Understanding u = dialog::Understand(m.parser(), grounder, m.kb(), utterance_, options);
    if (json_) {
      std::cout << u.ToJson().dump(2) << "\n";
      return 0;
    }
    if (u.readings.empty()) {
      std::cout << "no grounded parse for: " << utterance_.substr(0, 200) << (utterance_.size() > 200 ? "..." : "") << "\n";
      if (!u.unknown_words.empty()) std::cout << "unknown words: " << Join(u.unknown_words, ", ") << "\n";
      return 0;
    }
    int n = 0;
    for (const dialog::Reading& r : u.readings) {
      std::printf("%d. %s : %s  (score %.3f, weight %.3f)\n", ++n, r.category.c_str(), r.form.c_str(), r.score, r.weight);
      for (int i = 0; i < static_cast<int>(r.groundings.size()) && i < top_; ++i)
        std::printf("     %.4f  %s\n", r.groundings[i].second, r.groundings[i].first.c_str());
    }
    return 0;
  }

 private:
  std::string utterance_;
  int k_ = 5, top_ = 5;
  bool json_ = false;
  AgentFlags agent_;
};

GDA_DEFINE_COMMAND_FACTORY(GroundCommand)

}  // namespace gda::cli
