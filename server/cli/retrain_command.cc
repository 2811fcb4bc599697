// `gda retrain --data-dir D --from PHASE[,PHASE...] --base SNAPSHOT --out DIR`:
// the nightly job. Reads the finished conversations of the phases from the
// store, retrains concepts (and, unless --what perception, the parser) from
// them, and writes a new immutable snapshot whose manifest records the parent,
// the phases and counts used, the validation figures of the new snapshot and
// of its parent, and whether it may be promoted (no worse than its parent).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <iostream>
#include <sstream>

#include "agent/learning/retrainer.h"
#include "server/cli/agent_flags.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/progress_bar.h"
#include "server/cli/store_flags.h"
#include "server/store/conversation_tables.h"

namespace gda::cli {
namespace {

std::vector<std::string> SplitComma(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) out.push_back(part);
  return out;
}

}  // namespace

class RetrainCommand : public Command {
 public:
  std::string Name() const override { return "retrain"; }
  std::string Synopsis() const override {
    return "gda retrain --data-dir D --from PHASE[,PHASE...] --base SNAPSHOT|seed --out DIR [--what perception|all] "
           "[--epochs N] [--threads N] [--json]";
  }
  std::string Summary() const override {
    return "build a new agent snapshot from finished conversations (concept votes, induced parser pairs)";
  }
  void DefineFlags(FlagSet& flags) override {
    store_.Define(flags);
    flags.Add("from", &from_, "phases whose finished conversations to learn from, comma-separated");
    flags.Add("base", &base_, "the parent snapshot folder, or 'seed' for the Initial agent");
    flags.Add("out", &out_, "the new snapshot folder (must not exist or be empty)");
    flags.Add("what", &what_, "all (concepts and parser) or perception (concepts only: the paper's Trained*)");
    flags.Add("epochs", &options_.epochs, "rounds of latent-parse search + one perceptron epoch");
    flags.Add("threads", &options_.search.threads, "threads for the latent-parse search");
    flags.Add("search-k", &options_.search.k, "parses grounded per utterance in the latent-parse search");
    flags.Add("search-beam", &options_.search.cell_beam, "items kept per chart span in the latent-parse search");
    flags.Add("validation-share", &options_.validation_share,
              "share of workers held out to choose the round and gate promotion (0..0.5)");
    flags.Add("seed", &seed_, "seed of the worker split and example order");
    flags.Add("refit", &options_.refit, "retrain on every worker for the chosen rounds (unvalidated); default: keep the validated parser");
    flags.Add("assemble", &assemble_,
              "when no parse grounds to a pair's task, assemble a form for: none, answers (role answers), all");
    flags.Add("include-pilot", &include_pilot_, "learn from pilot (standalone) assignments too");
    flags.Add("vote-target", &vote_target_, "how the concept models turn an object's vote counts into a target: "
                                            "soft, soft_or_relative, relative, relative_soft, margin, majority "
                                            "(default: the base snapshot's)");
    flags.Add("json", &json_, "print only the final JSON line");
    agent_.world.Define(flags);
    flags.Add("word-vectors", &agent_.word_vectors, "let unknown words borrow the entries of similar words");
  }
  int Run() override {
    const auto phases = SplitComma(from_);
    if (phases.empty()) return Fail("give --from PHASE[,PHASE...]");
    if (base_.empty()) return Fail("give --base SNAPSHOT (a snapshot folder, or 'seed')");
    if (out_.empty()) return Fail("give --out DIR");
    if (what_ != "all" && what_ != "perception") return Fail("--what must be all or perception");
    if (options_.validation_share < 0 || options_.validation_share > 0.5)
      return Fail("--validation-share must be between 0 and 0.5");
    std::error_code ec;
    if (std::filesystem::exists(out_, ec) && !std::filesystem::is_empty(out_, ec))
      return Fail(out_ + " exists and is not empty; snapshots are immutable, choose a new --out");
    options_.parser = what_ == "all";
    using A = learning::LatentSearchOptions::Assemble;
    if (assemble_ == "none") options_.search.construct = A::kNone;
    else if (assemble_ == "answers") options_.search.construct = A::kAnswers;
    else if (assemble_ == "all") options_.search.construct = A::kAll;
    else return Fail("--assemble must be none, answers or all");
    options_.seed = static_cast<uint64_t>(seed_);
    ProgressBar bar("retrain");
    if (!json_)
      options_.progress = [&bar](const std::string& stage, int done, int total) { bar.Draw(done, total, stage); };

    auto db = store_.Open();
    if (!db.ok()) return Fail(db.status().message());
    auto conversations = store::LoadConversations(**db, {phases, include_pilot_});
    if (!conversations.ok()) return Fail(conversations.status().message());

    // Phases the base (and its ancestors) already learnt concept votes from.
    std::set<std::string> learnt;
    if (base_ != "seed") {
      agent_.model_dir = base_;
      std::ifstream in(base_ + "/manifest.json");
      nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
      if (!manifest.is_discarded() && manifest.contains("retrain") && manifest["retrain"].contains("phases_learnt"))
        for (const auto& p : manifest["retrain"]["phases_learnt"])
          if (p.is_string()) learnt.insert(p.get<std::string>());
    }
    options_.labels_already_learnt = learnt;
    if (!vote_target_.empty()) {
      auto target = perception::ParseVoteTarget(vote_target_);
      if (!target.ok()) return Fail(target.status().message());
      options_.vote_target = *target;
    }
    auto base = agent_.Load();
    if (!base.ok()) return Fail(base.status().message());
    auto shared_world = (*base)->shared_world();  // the world the base agent was loaded with

    learning::RetrainReport report;
    auto agent = learning::Retrain(**base, shared_world, *conversations, options_, &report);
    bar.Finish();
    if (!agent.ok()) return Fail(agent.status().message());

    nlohmann::json record = report.ToJson();
    record["parent"] = (*base)->id();
    record["parent_dir"] = base_;
    record["phases"] = phases;
    std::set<std::string> all_learnt = learnt;
    all_learnt.insert(phases.begin(), phases.end());
    record["phases_learnt"] = all_learnt;
    record["labels_skipped_from"] = learnt;
    record["what"] = what_;
    record["label_votes_in_store"] = conversations->labels.size();
    nlohmann::json extra = {{"parent", (*base)->id()}, {"promotable", report.promotable}, {"retrain", record}};
    const std::string description = what_ == "all" ? "retrained (concepts and parser) from " + from_
                                                   : "retrained (concepts only) from " + from_;
    auto id = (*agent)->Save(out_, description, extra);
    if (!id.ok()) return Fail(id.status().message());
    record["id"] = *id;
    record["out"] = out_;
    if (!json_) PrintSummary(report, *id);
    std::cout << record.dump() << "\n";
    return 0;
  }

 private:
  void PrintSummary(const learning::RetrainReport& r, const std::string& id) const {
    auto line = [](const char* name, const learning::ValidationFigures& f) {
      auto by = [&f](const char* a) { auto it = f.full_task_by_action.find(a);
                                      return it == f.full_task_by_action.end() ? 0.0 : 100 * it->second; };
      std::printf("  %-8s commands=%d full_task=%.1f%% (walk %.1f%%, bring %.1f%%, move %.1f%%) action=%.1f%% "
                  "parsed=%.1f%% concept_auc=%.3f (%d predicates)\n",
                  name, f.commands, 100 * f.full_task, by("walk"), by("bring"), by("move"), 100 * f.action,
                  100 * f.parsed, f.concept_auc, f.concept_predicates);
    };
    std::printf("snapshot %s written to %s in %.1f s\n", id.c_str(), out_.c_str(), r.seconds);
    std::printf("  dialogs=%d succeeded=%d pairs=%d found=%d labels=%d predicates=%d new_words=%zu synonyms=%zu\n",
                r.dialogs, r.succeeded, r.pairs, r.pairs_found, r.label_votes, r.predicates, r.new_words.size(),
                r.synonyms.size());
    std::printf("  validation on %d held-out workers (round %d chosen):\n", r.validation_workers, r.chosen_round);
    line("new", r.validation);
    line("parent", r.parent);
    std::printf("  %s\n", r.promotable ? "promotable" : "NOT promotable: worse than its parent on validation");
  }
  static int Fail(const std::string& message) {
    std::cerr << "gda retrain: " << message << "\n";
    return 1;
  }

  StoreFlags store_;
  AgentFlags agent_;
  std::string from_, base_, out_, what_ = "all", assemble_ = "all";
  int seed_ = 1;
  bool include_pilot_ = false, json_ = false;
  std::string vote_target_;
  learning::RetrainOptions options_;
};

GDA_DEFINE_COMMAND_FACTORY(RetrainCommand)

}  // namespace gda::cli
