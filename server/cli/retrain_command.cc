// `gda retrain --data-dir D --from PHASE[,PHASE...] --base SNAPSHOT --out DIR`:
// the nightly job. Reads the finished conversations of the phases from the
// store, retrains concepts (and, unless --what perception, the parser) from
// them, and writes a new immutable snapshot whose manifest records the parent,
// the phases and counts used, the validation figures of the new snapshot and
// of its parent, and whether it may be promoted (no worse than its parent).
// Scaled out: `--shard i/N --partial-out DIR` runs round 1's latent-parse
// search for one share of the pairs; `--merge DIR...` finishes from every
// share and writes the snapshot the one-machine run would (same content id).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <set>
#include <iostream>
#include <sstream>

#include "agent/learning/retrainer.h"
#include "server/cli/agent_flags.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/huge_pages.h"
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

constexpr const char* kPartialMagic = "gda-retrain-partial";
constexpr int kPartialVersion = 1;

nlohmann::json PartialToJson(const learning::PartialSearch& p) {
  nlohmann::json found = nlohmann::json::array();
  for (const auto& [i, pair] : p.found) found.push_back({{"pair", i}, {"utterance", pair.utterance},
                                                         {"category", pair.category}, {"form", pair.form}});
  return {{"format", kPartialMagic}, {"version", kPartialVersion}, {"shard", p.shard}, {"shards", p.shards},
          {"pairs", p.pairs}, {"inputs", p.inputs}, {"found", found},
          {"stats", {{"searched", p.stats.searched}, {"found", p.stats.found}, {"constructed", p.stats.constructed},
                     {"no_parse", p.stats.no_parse}, {"seconds", p.stats.seconds}}}};
}

Result<learning::PartialSearch> ReadPartial(const std::string& path) {
  std::ifstream in(path);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != kPartialMagic)
    return Status::Corruption(path + ": not a retrain partial (gda retrain --shard writes them)");
  if (j.value("version", 0) > kPartialVersion)
    return Status::Unsupported(path + ": partial version " + std::to_string(j.value("version", 0)) +
                               " is newer than this gda reads (" + std::to_string(kPartialVersion) + ")");
  try {
    learning::PartialSearch p;
    p.shard = j.at("shard").get<int>();
    p.shards = j.at("shards").get<int>();
    p.pairs = j.at("pairs").get<int>();
    p.inputs = j.at("inputs").get<std::string>();
    for (const auto& f : j.at("found"))
      p.found.push_back({f.at("pair").get<int>(), parser::TrainingPair{f.at("utterance").get<std::string>(),
                                                                     f.at("category").get<std::string>(),
                                                                     f.at("form").get<std::string>(), 0}});
    const auto& s = j.at("stats");
    p.stats.searched = s.at("searched").get<int>();
    p.stats.found = s.at("found").get<int>();
    p.stats.constructed = s.at("constructed").get<int>();
    p.stats.no_parse = s.at("no_parse").get<int>();
    p.stats.seconds = s.at("seconds").get<double>();
    return p;
  } catch (const nlohmann::json::exception& e) {
    return Status::Corruption(path + ": " + e.what());
  }
}

// Every partial in `dirs` (shard-I-of-N.json), checked to be one whole set.
Result<std::vector<learning::PartialSearch>> ReadPartials(const std::vector<std::string>& dirs) {
  std::vector<learning::PartialSearch> parts;
  std::map<int, std::string> seen;
  for (const std::string& dir : dirs) {
    std::error_code ec;
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("shard-", 0) == 0 && e.path().extension() == ".json") files.push_back(e.path().string());
    }
    if (ec) return Status::IoError("--merge " + dir + ": " + ec.message());
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) {
      auto p = ReadPartial(f);
      if (!p.ok()) return p.status();
      if (!parts.empty() && p->shards != parts.front().shards)
        return Status::InvalidArgument(f + " is one of " + std::to_string(p->shards) + " shards, " + seen.begin()->second +
                                       " one of " + std::to_string(parts.front().shards));
      if (seen.count(p->shard)) return Status::InvalidArgument(f + " repeats shard " + std::to_string(p->shard) +
                                                               " (also " + seen[p->shard] + ")");
      seen[p->shard] = f;
      parts.push_back(std::move(*p));
    }
  }
  if (parts.empty()) return Status::NotFound("no shard-*.json partials in the --merge folders");
  std::string missing;
  for (int i = 0; i < parts.front().shards; ++i)
    if (!seen.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (!missing.empty())
    return Status::NotFound("partials of shard(s) " + missing + " of " + std::to_string(parts.front().shards) +
                            " are missing (did those jobs fail?)");
  return parts;
}

// Writes `text` to `path` whole or not at all (a temporary name, then rename).
Status WriteWhole(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    out << text;
    out.flush();
    if (!out) return Status::IoError("cannot write " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Status::IoError("cannot rename " + tmp + " to " + path + ": " + ec.message());
  return Status::Ok();
}

}  // namespace

class RetrainCommand : public Command {
 public:
  std::string Name() const override { return "retrain"; }
  std::string Synopsis() const override {
    return "gda retrain --data-dir D --from PHASE[,PHASE...] --base SNAPSHOT|seed (--out DIR | --shard I/N "
           "--partial-out DIR | --merge DIR... --out DIR) [--what perception|all] [--epochs N] [--threads N] [--json]";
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
    flags.Add("search-max-millis", &options_.search.max_millis,
              "wall-clock bound per utterance in the latent-parse search (ms; 0: none). A bound makes results "
              "depend on machine load; shards and their merge must give the same value");
    flags.Add("shard", &shard_, "I/N: run only round 1's latent-parse search for pairs I, I+N, ... (0 <= I < N); "
                                "needs --partial-out, writes no snapshot");
    flags.Add("partial-out", &partial_out_, "folder for this shard's partial (shard-I-of-N.json, written whole)");
    flags.Add("merge", &merge_, "folder(s) of every shard's partial: finish the retrain from them and write --out "
                                "(the same snapshot as the one-machine run); same other flags as the shards");
    flags.Add("validation-share", &options_.validation_share,
              "share of workers held out to choose the round and gate promotion (0..0.5)");
    flags.Add("seed", &seed_, "seed of the worker split and example order");
    flags.Add("refit", &options_.refit, "retrain on every worker for the chosen rounds (unvalidated); default: keep the validated parser");
    flags.Add("validated-concepts", &validated_concepts_,
              "keep the concept models learnt from the training workers only; default: from every worker (the "
              "concept method has no setting the validation chooses), with the validated parser");
    flags.Add("assemble", &assemble_,
              "when no parse grounds to a pair's task, assemble a form for: none, answers (role answers), all");
    flags.Add("include-pilot", &include_pilot_, "learn from pilot (standalone) assignments too");
    flags.Add("vote-target", &vote_target_, "how the concept models turn an object's vote counts into a target: "
                                            "soft, soft_or_relative, relative, relative_soft, margin, majority "
                                            "(default: the base snapshot's)");
    flags.Add("json", &json_, "print only the final JSON line");
    flags.Add("huge-pages", &huge_pages_, "back the heap with transparent huge pages: a shard faults 3k pages "
                                          "instead of 16k, for ~25 % more RSS (--no-huge-pages)");
    agent_.world.Define(flags);
    flags.Add("word-vectors", &agent_.word_vectors, "let unknown words borrow the entries of similar words");
  }
  int Run() override {
    if (huge_pages_) AdviseHugePages();
    const auto phases = SplitComma(from_);
    if (phases.empty()) return Fail("give --from PHASE[,PHASE...]");
    if (base_.empty()) return Fail("give --base SNAPSHOT (a snapshot folder, or 'seed')");
    int shard = -1, shards = 0;
    if (!shard_.empty()) {
      char slash = 0;
      std::istringstream in(shard_);
      if (!(in >> shard >> slash >> shards) || slash != '/' || !in.eof() || shards < 1 || shard < 0 || shard >= shards)
        return Fail("--shard must be I/N with 0 <= I < N, e.g. 0/4; got '" + shard_ + "'");
      if (partial_out_.empty()) return Fail("--shard needs --partial-out DIR");
      if (!merge_.empty()) return Fail("give --shard or --merge, not both");
      if (what_ != "all") return Fail("--shard searches for parser pairs: it needs --what all");
    } else if (out_.empty()) {
      return Fail("give --out DIR");
    }
    if (!partial_out_.empty() && shard_.empty()) return Fail("--partial-out goes with --shard I/N");
    if (options_.search.max_millis <= 0) options_.search.max_millis = 1e12;  // no bound
    if (what_ != "all" && what_ != "perception") return Fail("--what must be all or perception");
    if (options_.validation_share < 0 || options_.validation_share > 0.5)
      return Fail("--validation-share must be between 0 and 0.5");
    std::error_code ec;
    if (!out_.empty() && std::filesystem::exists(out_, ec) && !std::filesystem::is_empty(out_, ec))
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
    options_.concepts_from_every_worker = !validated_concepts_;
    if (!vote_target_.empty()) {
      auto target = perception::ParseVoteTarget(vote_target_);
      if (!target.ok()) return Fail(target.status().message());
      options_.vote_target = *target;
    }
    auto base = agent_.Load();
    if (!base.ok()) return Fail(base.status().message());
    auto shared_world = (*base)->shared_world();  // the world the base agent was loaded with

    if (shard >= 0) return RunShard(**base, shared_world, *conversations, shard, shards);
    std::vector<learning::PartialSearch> partials;
    if (!merge_.empty()) {
      std::vector<std::string> dirs;
      for (const std::string& m : merge_)
        for (const std::string& d : SplitComma(m)) dirs.push_back(d);
      auto read = ReadPartials(dirs);
      if (!read.ok()) return Fail(read.status().message());
      partials = std::move(*read);
      options_.first_round = &partials;
    }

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
    if (!partials.empty()) record["merged_shards"] = partials.front().shards;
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
  int RunShard(const dialog::AgentModel& base, std::shared_ptr<const world::World> world,
               const learning::Conversations& conversations, int shard, int shards) {
    auto part = learning::SearchFirstRoundShard(base, world, conversations, options_, shard, shards);
    if (!part.ok()) return Fail(part.status().message());
    std::error_code ec;
    std::filesystem::create_directories(partial_out_, ec);
    if (ec) return Fail("cannot create --partial-out " + partial_out_ + ": " + ec.message());
    const std::string path =
        partial_out_ + "/shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".json";
    Status s = WriteWhole(path, PartialToJson(*part).dump() + "\n");
    if (!s.ok()) return Fail(s.message());
    nlohmann::json line = {{"shard", shard}, {"shards", shards}, {"pairs", part->pairs},
                           {"searched", part->stats.searched}, {"found", part->stats.found},
                           {"constructed", part->stats.constructed}, {"seconds", part->stats.seconds},
                           {"partial", path}};
    if (!json_)
      std::printf("shard %d/%d: searched %d of %d pairs, %d found a parse, %d assembled, in %.1f s; wrote %s\n", shard,
                  shards, part->stats.searched, part->pairs, part->stats.found, part->stats.constructed,
                  part->stats.seconds, path.c_str());
    std::cout << line.dump() << "\n";
    return 0;
  }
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
  std::string from_, base_, out_, what_ = "all", assemble_ = "all", shard_, partial_out_;
  std::vector<std::string> merge_;
  int seed_ = 1;
  bool include_pilot_ = false, json_ = false, huge_pages_ = true;
  std::string vote_target_;
  bool validated_concepts_ = false;
  learning::RetrainOptions options_;
};

GDA_DEFINE_COMMAND_FACTORY(RetrainCommand)

}  // namespace gda::cli
