// `gda eval-parser --pairs FILE.jsonl`: parses and grounds each worker command
// (and each role answer) of a study pair file with the agent, and scores the
// top grounded action against the task the worker was given: exact match and
// role precision/recall/F1 per action type, coverage, latency, a JSON line.
#include <chrono>
#include <iostream>

#include <sstream>

#include "agent/dialog/command_eval.h"
#include "agent/learning/validation.h"
#include "server/cli/store_flags.h"
#include "server/store/conversation_tables.h"
#include "agent/dialog/understanding.h"
#include "agent/perception/label_set.h"
#include "server/cli/agent_flags.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"

namespace gda::cli {

class EvalParserCommand : public Command {
 public:
  std::string Name() const override { return "eval-parser"; }
  std::string Synopsis() const override {
    return "gda eval-parser (--pairs FILE.jsonl | --data-dir D --from PHASE[,...] [--held-out SHARE]) [--model DIR] "
           "[--labels FILE] [--k N] [--json]";
  }
  std::string Summary() const override { return "score parse + ground of study commands against their tasks"; }
  void DefineFlags(FlagSet& flags) override {
    flags.Add("pairs", &pairs_path_, "study commands, one JSON object a line (task, command, role_answers)");
    store_.Define(flags);
    flags.Add("from", &from_, "instead of --pairs: the finished dialogs of these phases in the store (first commands)");
    flags.Add("held-out", &held_out_,
              "with --from: only the workers gda retrain holds out with this --validation-share (0: all workers)");
    flags.Add("seed", &seed_, "with --held-out: the seed of the worker split (gda retrain --seed)");
    flags.Add("labels", &labels_path_, "oidx,predicate,label CSV the concept models are trained on first");
    flags.Add("k", &k_, "parses grounded per utterance");
    flags.Add("json", &json_, "print only the JSON summary (pretty)");
    flags.Add("verbose", &verbose_, "print every command (and role answer) with what it grounded to");
    agent_.Define(flags);
  }
  int Run() override {
    if (pairs_path_.empty() == from_.empty())
      return Fail(Status::InvalidArgument("give --pairs FILE.jsonl or --data-dir D --from PHASES"));
    auto pairs = pairs_path_.empty() ? PairsFromStore() : dialog::LoadCommandPairs(pairs_path_);
    if (!pairs.ok()) return Fail(pairs.status());
    auto model = agent_.Load();
    if (!model.ok()) return 1;
    dialog::AgentModel& m = **model;
    if (!labels_path_.empty()) {
      auto labels = perception::LoadLabelFile(labels_path_, m.world().objects());
      if (!labels.ok()) return Fail(labels.status());
      if (Status s = m.mutable_concepts().AddLabels(*labels); !s.ok()) return Fail(s);
    }
    grounding::Grounder grounder(&m.kb(), &m.lexicon().ontology(), grounding::GroundingOptions{m.config().items},
                                 [&m](const std::string& p, int o) { return m.concepts().Confidence(p, o); });
    const semantics::Ontology& ontology = m.lexicon().ontology();
    dialog::CommandEvaluation eval;
    for (const dialog::CommandPair& pair : *pairs) {
      dialog::UnderstandingOptions options;
      options.k = k_;
      options.command = true;  // as the first turn reads it
      auto start = std::chrono::steady_clock::now();
      dialog::Understanding u = dialog::Understand(m.parser(), grounder, m.kb(), pair.command, options);
      eval.AddLatency(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      dialog::TaskValues top = dialog::TopAction(u);
      eval.AddCommand(pair.task, top, dialog::BeliefArgmax(u), !u.readings.empty());
      if (verbose_) PrintCommand(pair, top);
      for (const dialog::RoleAnswer& a : pair.role_answers) {
        auto truth = pair.task.find(a.role);
        if (truth == pair.task.end()) continue;  // asked about a role the task does not have
        options.asked_role = a.role;
        options.command = false;
        dialog::Understanding ua = dialog::Understand(m.parser(), grounder, m.kb(), a.utterance, options);
        std::string answer = dialog::TopAnswer(ua, a.role, ontology);
        eval.AddAnswer(a.role, truth->second, answer, !ua.readings.empty());
        if (verbose_)
          std::cout << (answer == truth->second ? "  ok   " : "  miss ") << dialog::RoleName(a.role) << ": "
                    << a.utterance << "\n       truth: " << truth->second << "  got: " << (answer.empty() ? "-" : answer)
                    << "\n";
      }
    }
    nlohmann::json summary = eval.ToJson();
    summary["pairs"] = pairs_path_.empty() ? "store:" + from_ : pairs_path_;
    if (!from_.empty()) summary["held_out"] = held_out_;
    summary["model"] = agent_.model_dir.empty() ? "initial" : agent_.model_dir;
    summary["labels"] = labels_path_;
    if (json_) {
      std::cout << summary.dump(2) << "\n";
      return 0;
    }
    std::cout << eval.Report() << summary.dump() << "\n";
    return 0;
  }

 private:
  // The first command (and the role answers) of each finished dialog of the
  // phases, with the task the worker was shown as the truth.
  Result<std::vector<dialog::CommandPair>> PairsFromStore() const {
    std::vector<std::string> phases;
    std::stringstream in(from_);
    for (std::string p; std::getline(in, p, ',');)
      if (!p.empty()) phases.push_back(p);
    auto db = store_.Open();
    if (!db.ok()) return db.status();
    auto conv = store::LoadConversations(**db, {phases, false});
    if (!conv.ok()) return conv.status();
    std::vector<dialog::CommandPair> out;
    for (const learning::FinishedDialog& d : conv->dialogs) {
      if (!d.performed || d.commands.empty()) continue;
      if (held_out_ > 0 && !learning::IsValidationWorker(d.worker, held_out_, static_cast<uint64_t>(seed_))) continue;
      out.push_back({d.drawn, d.commands.front(), {d.commands.begin() + 1, d.commands.end()}, d.role_answers});
    }
    return out;
  }
  static std::string Values(const dialog::TaskValues& v) {
    std::string out;
    for (const auto& [role, value] : v) out += std::string(out.empty() ? "" : " ") + dialog::RoleName(role) + "=" + value;
    return out.empty() ? "-" : out;
  }
  static void PrintCommand(const dialog::CommandPair& pair, const dialog::TaskValues& top) {
    std::cout << (top == pair.task ? "OK   " : "MISS ") << pair.command << "\n     task: " << Values(pair.task)
              << "\n     got:  " << Values(top) << "\n";
  }
  static int Fail(const Status& s) {
    std::cerr << "eval-parser: " << s.message() << "\n";
    return 1;
  }

  std::string pairs_path_, labels_path_, from_;
  double held_out_ = 0;
  int seed_ = 1;
  StoreFlags store_;
  int k_ = 5;
  bool json_ = false, verbose_ = false;
  AgentFlags agent_;
};

GDA_DEFINE_COMMAND_FACTORY(EvalParserCommand)

}  // namespace gda::cli
