#include "agent/learning/retrainer.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <map>
#include <set>

#include "agent/dialog/new_words.h"
#include "agent/grounding/knowledge_base.h"
#include "agent/parser/training_pairs.h"
#include "agent/perception/label_set.h"

namespace gda::learning {
namespace {

using Clock = std::chrono::steady_clock;

// English closed-class words (pronouns, determiners, prepositions, auxiliaries,
// conjunctions, a few interjections): never names of properties of things,
// whatever a hurried worker answered when asked whether 'your' means 'can'.
bool ClosedClass(const std::string& w) {
  // Not a word at all: the original agent stored colliding new words as "b_0".
  for (char c : w)
    if (c < 'a' || c > 'z') return true;
  static const std::set<std::string> kWords = {
      "a", "an", "the", "this", "that", "these", "those", "it", "its", "i", "me", "my", "you", "your", "yours",
      "he", "him", "his", "she", "her", "we", "us", "our", "they", "them", "their", "what", "which", "who", "whom",
      "whose", "where", "when", "why", "how", "is", "are", "was", "were", "be", "been", "being", "am", "do", "does",
      "did", "dont", "doesnt", "didnt", "have", "has", "had", "will", "would", "shall", "should", "could",
      "may", "might", "must", "want", "wants", "wish", "going", "go", "get", "and", "or", "but", "nor", "so", "if",
      "then", "than", "to", "of", "in", "on", "at", "by", "for", "from", "with", "into", "onto", "over", "under",
      "beside", "near", "next", "about", "above", "below", "between", "through", "any", "anywhere", "some",
      "another", "other", "all", "each", "every", "no", "not", "yes", "ok", "okay", "hi", "hello", "please",
      "thanks", "looks", "look", "like", "immediately", "there", "here", "now", "just", "very", "also", "too",
      "la", "x"};
  return w.size() < 3 || kWords.count(w) > 0;
}

// Better on the held-out commands: ValidationFigures::Score, then coverage.
bool Better(const ValidationFigures& a, const ValidationFigures& b) {
  if (a.Score() != b.Score()) return a.Score() > b.Score();
  return a.parsed > b.parsed;
}

std::set<std::string> Workers(const Conversations& c) {
  std::set<std::string> w;
  for (const FinishedDialog& d : c.dialogs) w.insert(d.worker);
  return w;
}

// Rounds of latent search and one perceptron epoch over `model`, in place.
// With `validation` dialogs, each round is scored and the best model kept in
// *best (round 0 is the model as given); otherwise all rounds run.
struct RoundRunner {
  const world::World* world = nullptr;
  std::shared_ptr<const parser::WordVectors> vectors;
  const perception::ConceptStore* concepts = nullptr;
  const std::vector<parser::TrainingPair>* seed_pairs = nullptr;
  const std::vector<int>* items = nullptr;
  const RetrainOptions* options = nullptr;

  std::unique_ptr<parser::SimilarityIndex> Similarity(const parser::ParserModel& m) const {
    if (!vectors) return nullptr;
    return std::make_unique<parser::SimilarityIndex>(vectors, m.lexicon->BorrowableWords());
  }

  ValidationFigures Score(const parser::ParserModel& m, const std::vector<FinishedDialog>& dialogs) const {
    ValidationFigures f;
    auto similarity = Similarity(m);
    ScoreCommands(*m.lexicon, m.weights, similarity.get(), world->office(), *items, *concepts, dialogs, &f);
    return f;
  }

  Status Run(int rounds, const std::vector<GroundedPair>& pairs, const std::vector<FinishedDialog>* validation,
             parser::ParserModel* model, std::vector<RoundFigures>* figures, parser::ParserModel* best,
             int* best_round, int* last_found) const {
    ValidationFigures best_figures;
    if (validation) {
      best_figures = Score(*model, *validation);
      figures->push_back({0, 0, 0, best_figures});
      GDA_ASSIGN_OR_RETURN(*best, model->Clone());
      *best_round = 0;
    }
    for (int round = 1; round <= rounds; ++round) {
      if (options->progress) options->progress("search", round - 1, rounds);
      auto similarity = Similarity(*model);
      SearchWorld sw;
      sw.lexicon = model->lexicon.get();
      sw.weights = &model->weights;
      sw.similarity = similarity.get();
      sw.office = &world->office();
      sw.grounding.items = *items;
      sw.concepts = [c = concepts](const std::string& p, int o) { return c->Confidence(p, o); };
      LatentSearchStats stats;
      auto found = SearchLatentForms(sw, pairs, options->search, &stats);
      if (!found.ok()) return found.status();
      std::vector<parser::TrainingPair> training = *seed_pairs;
      for (auto& f : *found)
        if (f) training.push_back(std::move(*f));
      *last_found = stats.found;
      if (options->progress) options->progress("train", round - 1, rounds);
      const size_t entries_before = model->lexicon->entries().size();
      parser::CkyParser trainer_parser(model->lexicon.get(), &model->weights, nullptr);
      parser::TrainOptions t;
      t.epochs = 1;
      t.seed = options->seed * 1000 + round;
      t.induction.max_entry_constants = options->max_entry_constants;
      parser::PerceptronTrainer trainer(&trainer_parser, t);
      auto epoch = trainer.Train(training, &model->weights);
      if (!epoch.ok()) return epoch.status();
      RoundFigures rf{round, stats.found, static_cast<int>(model->lexicon->entries().size() - entries_before), {}};
      spdlog::info("round {}: {} of {} pairs found a parse, {} assembled ({:.1f} s); {} entries induced", round,
                   stats.found, stats.searched, stats.constructed, stats.seconds, rf.induced_entries);
      if (validation) {
        if (options->progress) options->progress("validate", round - 1, rounds);
        rf.validation = Score(*model, *validation);
        // With nobody held out there is nothing to choose by: the last round is kept.
        if (Better(rf.validation, best_figures) || rf.validation.commands == 0) {
          best_figures = rf.validation;
          GDA_ASSIGN_OR_RETURN(*best, model->Clone());
          *best_round = round;
        }
      }
      figures->push_back(rf);
    }
    return Status::Ok();
  }
};

}  // namespace

nlohmann::json RetrainReport::ToJson() const {
  nlohmann::json rounds_j = nlohmann::json::array();
  for (const RoundFigures& r : rounds)
    rounds_j.push_back({{"round", r.round},
                        {"pairs_found", r.pairs_found},
                        {"induced_entries", r.induced_entries},
                        {"validation", r.validation.ToJson()}});
  nlohmann::json syn = nlohmann::json::array();
  for (const auto& [w, n] : synonyms) syn.push_back({w, n});
  return {{"dialogs", dialogs},
          {"succeeded", succeeded},
          {"workers", workers},
          {"validation_workers", validation_workers},
          {"pairs", pairs},
          {"pairs_found", pairs_found},
          {"contradictions_dropped", contradictions},
          {"label_votes", label_votes},
          {"labelled_predicates", labelled_predicates},
          {"predicates", predicates},
          {"new_words", new_words},
          {"synonyms", syn},
          {"lexical_entries", {{"before", lexical_entries_before}, {"after", lexical_entries_after}}},
          {"rounds", rounds_j},
          {"chosen_round", chosen_round},
          {"validation", validation.ToJson()},
          {"parent_validation", parent.ToJson()},
          {"promotable", promotable},
          {"seconds", seconds}};
}

Status LearnConcepts(const Conversations& conversations, const world::Office& office, parser::Lexicon* lexicon,
                     perception::ConceptStore* concepts, RetrainReport* report,
                     const std::set<std::string>& skip_phases) {
  auto kb = grounding::KnowledgeBase::Build(office, lexicon->ontology());
  if (!kb.ok()) return kb.status();
  const std::set<std::string> names = dialog::NameWords(office);
  auto add_lines = [&](const std::vector<std::string>& lines) -> Status {
    for (const std::string& line : lines) {
      auto entry = lexicon->ParseLine(line);
      if (!entry.ok()) return entry.status();
      entry->source = parser::EntrySource::kInduced;  // learnt from conversations, not seed
      lexicon->Add(std::move(*entry));
    }
    return Status::Ok();
  };
  // Synonymy by vote: more yes than no makes the new word share its neighbour's meaning.
  // One careless yes is common (workers agreed that 'green' means 'color'): two are needed.
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> votes;  // yes, no
  for (const SynonymyVote& v : conversations.synonymy) {
    if (skip_phases.count(v.phase)) continue;
    auto& [yes, no] = votes[{v.new_word, v.neighbour}];
    ++(v.same ? yes : no);
  }
  for (const auto& [key, count] : votes) {
    const auto& [word, neighbour] = key;
    if (count.first < 2 || count.first <= count.second || concepts->Has(word) || names.count(word) || ClosedClass(word)) continue;
    const std::string of = concepts->Canonical(neighbour);
    if (of.empty() || !concepts->AddSynonym(word, of).ok()) continue;
    GDA_RETURN_IF_ERROR(add_lines(dialog::SynonymEntryLines(word, neighbour, *lexicon, *kb)));
    report->synonyms.push_back({word, neighbour});
  }
  // Votes summed per (predicate, object); a word the agent never had becomes a predicate.
  perception::LabelSet labels;
  auto type = lexicon->ontology().types().Parse("<i,t>");
  if (!type.ok()) return type.status();
  for (const ConceptVote& v : conversations.labels) {
    if (skip_phases.count(v.phase)) continue;
    if (!concepts->Has(v.predicate)) {
      if (names.count(v.predicate) || ClosedClass(v.predicate)) continue;
      if (!lexicon->ontology().Find(v.predicate)) {
        auto added = lexicon->ontology().Add(v.predicate, *type, false);
        if (!added.ok()) continue;  // not a word the ontology can hold
        GDA_RETURN_IF_ERROR(add_lines(dialog::NewConceptEntryLines(v.predicate)));
      }
      if (!concepts->AddPredicate(v.predicate).ok()) continue;
      report->new_words.push_back(v.predicate);
    }
    labels.Add(v.predicate, v.oidx, v.applies);
    ++report->label_votes;
  }
  report->labelled_predicates = static_cast<int>(labels.votes.size());
  GDA_RETURN_IF_ERROR(concepts->AddLabels(labels));
  report->predicates = static_cast<int>(concepts->Predicates().size());
  return Status::Ok();
}

Result<std::unique_ptr<dialog::AgentModel>> Retrain(const dialog::AgentModel& base,
                                                    std::shared_ptr<const world::World> world,
                                                    const Conversations& conversations, const RetrainOptions& options,
                                                    RetrainReport* report) {
  const auto start = Clock::now();
  RetrainReport local;
  RetrainReport& r = report ? *report : local;
  r = RetrainReport();
  Conversations train, validation;
  SplitByWorker(conversations, options.validation_share, options.seed, &train, &validation);
  r.workers = static_cast<int>(Workers(conversations).size());
  r.validation_workers = static_cast<int>(Workers(validation).size());
  r.lexical_entries_before = static_cast<int>(base.lexicon().entries().size());
  r.parent = Validate(base, validation);  // takes the base's parse lock

  auto seed_pairs = parser::LoadTrainingPairs(world->paths().data_dir + "/parsing/parser_init_commands.txt");
  if (!seed_pairs.ok()) return seed_pairs.status();
  const std::vector<int> items = base.config().items;
  if (options.progress) options.progress("concepts", 0, 1);

  // The held-out model: learnt from the training workers only, scored on the rest.
  parser::ParserModel held_out;
  perception::ConceptStore held_out_concepts = base.concepts();
  perception::ConceptModelOptions concept_options = base.concepts().options();
  if (options.vote_target) concept_options.vote_target = *options.vote_target;
  held_out_concepts.set_options(concept_options);
  {
    std::lock_guard<std::mutex> lock(base.parse_mutex());
    GDA_ASSIGN_OR_RETURN(held_out, base.CopyParserModel());
  }
  GDA_RETURN_IF_ERROR(LearnConcepts(train, world->office(), held_out.lexicon.get(), &held_out_concepts, &r,
                                    options.labels_already_learnt));

  RoundRunner runner;
  runner.world = world.get();
  runner.vectors = base.word_vectors();
  runner.seed_pairs = &*seed_pairs;
  runner.items = &items;
  runner.options = &options;

  PairInductionStats pair_stats;
  std::vector<GroundedPair> train_pairs = InducePairs(train.dialogs, &pair_stats);
  r.dialogs = pair_stats.dialogs;
  r.succeeded = pair_stats.succeeded;
  r.pairs = pair_stats.pairs;
  r.contradictions = pair_stats.contradictions;
  parser::ParserModel best;
  int best_round = 0, last_found = 0;
  if (options.parser) {
    runner.concepts = &held_out_concepts;
    GDA_RETURN_IF_ERROR(runner.Run(options.epochs, train_pairs, &validation.dialogs, &held_out, &r.rounds, &best,
                                   &best_round, &last_found));
    r.chosen_round = best_round;
    r.pairs_found = best_round > 0 ? r.rounds[best_round].pairs_found : 0;
  } else {
    best = std::move(held_out);
  }
  auto agent = dialog::AgentModel::FromParts(world, std::move(best), held_out_concepts, base.config(),
                                             runner.vectors != nullptr);
  if (!agent.ok()) return agent.status();
  r.validation = Validate(**agent, validation);
  r.promotable = r.validation.NoWorseThan(r.parent);

  if (options.refit && options.validation_share > 0) {
    // Every worker's conversations, the chosen number of rounds; not validated.
    RetrainReport all;
    parser::ParserModel final_model;
    perception::ConceptStore final_concepts = base.concepts();
    final_concepts.set_options(concept_options);
    {
      std::lock_guard<std::mutex> lock(base.parse_mutex());
      GDA_ASSIGN_OR_RETURN(final_model, base.CopyParserModel());
    }
    GDA_RETURN_IF_ERROR(LearnConcepts(conversations, world->office(), final_model.lexicon.get(), &final_concepts,
                                      &all, options.labels_already_learnt));
    if (options.parser && best_round > 0) {
      runner.concepts = &final_concepts;
      std::vector<RoundFigures> refit_rounds;
      parser::ParserModel unused;
      int unused_round = 0;
      GDA_RETURN_IF_ERROR(runner.Run(best_round, InducePairs(conversations.dialogs, nullptr), nullptr, &final_model,
                                     &refit_rounds, &unused, &unused_round, &last_found));
    }
    auto refit = dialog::AgentModel::FromParts(world, std::move(final_model), std::move(final_concepts),
                                               base.config(), runner.vectors != nullptr);
    if (!refit.ok()) return refit.status();
    agent = std::move(refit);
    r.label_votes = all.label_votes;
    r.labelled_predicates = all.labelled_predicates;
    r.predicates = all.predicates;
    r.new_words = all.new_words;
    r.synonyms = all.synonyms;
  }
  r.lexical_entries_after = static_cast<int>((*agent)->lexicon().entries().size());
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return std::move(*agent);
}

}  // namespace gda::learning
