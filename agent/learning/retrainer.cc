#include "agent/learning/retrainer.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <set>

#include "agent/dialog/new_words.h"
#include "agent/learning/descriptions.h"
#include "agent/learning/word_kinds.h"
#include "agent/grounding/knowledge_base.h"
#include "agent/parser/features.h"
#include "agent/parser/lexicon_inducer.h"
#include "agent/parser/training_pairs.h"
#include "agent/perception/label_set.h"
#include "agent/util/crypto.h"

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
      "nothing", "something", "anything", "everything",
      "la", "x"};
  return w.size() < 3 || kWords.count(w) > 0;
}

// Seed words none of whose seed entries is a command (category M...): nouns,
// adjectives, determiners, prepositions. They get no command sense from
// induction (InductionOptions::no_command_senses).
std::set<std::string> NonCommandWords(const parser::Lexicon& lexicon) {
  std::set<std::string> seen, command;
  for (const parser::LexicalEntry& e : lexicon.entries()) {
    if (e.source != parser::EntrySource::kSeed || e.tokens.size() != 1) continue;
    seen.insert(e.tokens[0]);
    if (parser::IsCommandCategory(lexicon.categories().ToString(e.category))) command.insert(e.tokens[0]);
  }
  std::set<std::string> out;
  for (const std::string& w : seen)
    if (!command.count(w)) out.insert(w);
  return out;
}

// `base` plus the entries `round` induced for words `base` lacks, with their
// weights: what a round learnt of new words ("navigate", "proceed", "iffice"),
// without what it changed in the words the base already read.
Result<parser::ParserModel> WithNewWords(const parser::ParserModel& base, const parser::ParserModel& round) {
  GDA_ASSIGN_OR_RETURN(parser::ParserModel out, base.Clone());
  for (const parser::LexicalEntry& e : round.lexicon->entries()) {
    if (e.source != parser::EntrySource::kInduced ||
        std::any_of(e.tokens.begin(), e.tokens.end(), [&](const std::string& t) { return base.lexicon->HasWord(t); }))
      continue;
    auto entry = out.lexicon->ParseLine(round.lexicon->EntryLine(e));
    if (!entry.ok()) return entry.status();
    entry->source = parser::EntrySource::kInduced;
    const uint64_t key = parser::feature::LexicalKey(entry->key);
    out.lexicon->Add(std::move(*entry));
    out.weights.Set(key, round.weights.Get(parser::feature::LexicalKey(e.key)));
  }
  return out;
}

// Better on the held-out commands: ValidationFigures::Score, then coverage.
bool Better(const ValidationFigures& a, const ValidationFigures& b) {
  if (a.Score() != b.Score()) return a.Score() > b.Score();
  return a.parsed > b.parsed;
}

// What a retrained parser must show to replace the one it was trained from:
// a better score, and more held-out items better than worse beyond chance
// (one-sided sign test, p <= kReplaceP). A whole parser reads every command
// differently, also those nobody validated; on the ICRA folds a round 1 that
// won by one command (action 64.2 -> 65.0 %: 2 of 464 items better, none
// worse, p = 0.25) read v2's walks worse and the test rooms' descriptions
// worse (*the lab furthest to the right* as next to an eastern room). Before,
// a win by one command's worth (1 / (3 n) of the score) sufficed.
constexpr double kReplaceP = 0.05;
bool ClearlyBetter(const ValidationFigures& a, const ValidationFigures& b) {
  return a.commands > 0 && a.Score() > b.Score() && PairedSignTest(a, b).p <= kReplaceP;
}

std::set<std::string> Workers(const Conversations& c) {
  std::set<std::string> w;
  for (const FinishedDialog& d : c.dialogs) w.insert(d.worker);
  return w;
}

Result<std::vector<std::optional<parser::TrainingPair>>> Merge(const std::vector<PartialSearch>& parts, size_t pairs,
                                                               LatentSearchStats* stats);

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

  SearchWorld Searching(const parser::ParserModel& m, const parser::SimilarityIndex* similarity) const {
    SearchWorld sw;
    sw.lexicon = m.lexicon.get();
    sw.weights = &m.weights;
    sw.similarity = similarity;
    sw.office = &world->office();
    sw.grounding.items = *items;
    sw.concepts = [c = concepts](const std::string& p, int o) { return c->Confidence(p, o); };
    return sw;
  }

  // `first_round`, when given, is round 1's search already done (by shards).
  Status Run(int rounds, const std::vector<GroundedPair>& pairs, const std::vector<FinishedDialog>* validation,
             parser::ParserModel* model, std::vector<RoundFigures>* figures, parser::ParserModel* best,
             int* best_round, int* last_found, const std::vector<PartialSearch>* first_round = nullptr,
             bool* new_words_only = nullptr) const {
    ValidationFigures best_figures;
    parser::ParserModel base;  // round 0, for each round's new words alone
    if (validation) {
      best_figures = Score(*model, *validation);
      figures->push_back({0, 0, 0, best_figures, {}, {}});
      GDA_ASSIGN_OR_RETURN(*best, model->Clone());
      GDA_ASSIGN_OR_RETURN(base, model->Clone());
      *best_round = 0;
    }
    if (new_words_only) *new_words_only = false;
    const std::set<std::string> non_command_words = NonCommandWords(*model->lexicon);
    for (int round = 1; round <= rounds; ++round) {
      if (options->progress) options->progress("search", round - 1, rounds);
      auto similarity = Similarity(*model);
      LatentSearchStats stats;
      auto found = round == 1 && first_round ? Merge(*first_round, pairs.size(), &stats)
                                             : SearchLatentForms(Searching(*model, similarity.get()), pairs,
                                                                 options->search, &stats);
      if (!found.ok()) return found.status();
      std::vector<parser::TrainingPair> training = *seed_pairs;
      for (auto& f : *found) {
        if (!f) continue;
        spdlog::debug("round {} pair: {} => {} : {}", round, f->utterance, f->category, f->form);
        training.push_back(std::move(*f));
      }
      *last_found = stats.found;
      if (options->progress) options->progress("train", round - 1, rounds);
      const size_t entries_before = model->lexicon->entries().size();
      parser::CkyParser trainer_parser(model->lexicon.get(), &model->weights, nullptr);
      parser::TrainOptions t;
      t.epochs = 1;
      t.seed = options->seed * 1000 + round;
      t.induction.max_entry_constants = options->max_entry_constants;
      t.induction.plain_function_words = true;
      t.induction.fixed_words = dialog::NameWords(world->office());
      t.induction.no_lone_people_or_rooms = true;
      t.induction.no_command_senses = non_command_words;
      parser::PerceptronTrainer trainer(&trainer_parser, t);
      auto epoch = trainer.Train(training, &model->weights);
      if (!epoch.ok()) return epoch.status();
      RoundFigures rf{round, stats.found, static_cast<int>(model->lexicon->entries().size() - entries_before), {}, {}, {}};
      spdlog::info("round {}: {} of {} pairs found a parse, {} assembled ({:.1f} s); {} entries induced", round,
                   stats.found, stats.searched, stats.constructed, stats.seconds, rf.induced_entries);
      if (validation) {
        if (options->progress) options->progress("validate", round - 1, rounds);
        rf.validation = Score(*model, *validation);
        rf.against_chosen = PairedSignTest(rf.validation, best_figures);
        // With nobody held out there is nothing to choose by: the last round is kept.
        if (ClearlyBetter(rf.validation, best_figures) || rf.validation.commands == 0) {
          best_figures = rf.validation;
          GDA_ASSIGN_OR_RETURN(*best, model->Clone());
          *best_round = round;
          if (new_words_only) *new_words_only = false;
        }
        if (new_words_only && rf.validation.commands > 0) {
          // The round's new words on the base parser: a candidate of its own.
          GDA_ASSIGN_OR_RETURN(parser::ParserModel words, WithNewWords(base, *model));
          rf.new_words_validation = Score(words, *validation);
          // Against the base parser itself a tie is enough: the words were
          // taught by the training workers, and the held-out ones (~120
          // commands) rarely use any of them, so "no worse" is all they can say.
          const bool over_base = *best_round == 0 && !Better(best_figures, rf.new_words_validation);
          if (Better(rf.new_words_validation, best_figures) || over_base) {
            best_figures = rf.new_words_validation;
            *best = std::move(words);
            *best_round = round;
            *new_words_only = true;
          }
        }
      }
      figures->push_back(rf);
    }
    return Status::Ok();
  }
};

// The dialogs whose concept evidence is new to the base (not of phases it learnt already).
std::vector<FinishedDialog> DialogsToLearn(const Conversations& conversations, const RetrainOptions& options) {
  std::vector<FinishedDialog> dialogs;
  for (const FinishedDialog& d : conversations.dialogs)
    if (!options.labels_already_learnt.count(d.phase)) dialogs.push_back(d);
  return dialogs;
}

// Descriptions of the patients of `conversations`' successful dialogs (phases
// the base already learnt from left out), read with `model`'s parser, added to
// `concepts` (see descriptions.h).
Status LearnDescriptions(const parser::ParserModel& model, const Conversations& conversations,
                         const RoundRunner& runner, perception::ConceptStore* concepts, RetrainReport* report) {
  const std::vector<FinishedDialog> dialogs = DialogsToLearn(conversations, *runner.options);
  auto similarity = runner.Similarity(model);
  DescriptionStats stats;
  auto described = CollectDescriptions(*model.lexicon, model.weights, similarity.get(), runner.world->office(),
                                       *runner.items, *concepts, InducePairs(dialogs, nullptr), &stats);
  report->descriptions_read = stats.utterances;
  report->described_objects = stats.pairs;
  return AddDescriptions(described, concepts);
}

// The shards' round-1 results as one search over all `pairs` would return them.
Result<std::vector<std::optional<parser::TrainingPair>>> Merge(const std::vector<PartialSearch>& parts, size_t pairs,
                                                               LatentSearchStats* stats) {
  std::vector<std::optional<parser::TrainingPair>> found(pairs);
  *stats = LatentSearchStats();
  for (const PartialSearch& part : parts) {
    for (const auto& [i, pair] : part.found) {
      if (i < 0 || static_cast<size_t>(i) >= pairs || static_cast<size_t>(i) % part.shards != static_cast<size_t>(part.shard))
        return Status::InvalidArgument("shard " + std::to_string(part.shard) + " holds pair " + std::to_string(i) +
                                       ", not one of its own");
      found[i] = pair;
    }
    stats->searched += part.stats.searched;
    stats->found += part.stats.found;
    stats->constructed += part.stats.constructed;
    stats->no_parse += part.stats.no_parse;
    stats->seconds = std::max(stats->seconds, part.stats.seconds);
  }
  if (static_cast<size_t>(stats->searched) != pairs)
    return Status::InvalidArgument("the shards searched " + std::to_string(stats->searched) + " pairs, the run has " +
                                   std::to_string(pairs));
  return found;
}

// Everything the rounds start from: the worker split, the seed pairs, the
// held-out model with the training workers' concepts learnt, the induced pairs.
struct Prepared {
  Conversations train, validation;
  std::vector<parser::TrainingPair> seed_pairs;
  std::vector<int> items;
  parser::ParserModel held_out;
  std::optional<perception::ConceptStore> held_out_concepts;
  perception::ConceptModelOptions concept_options;
  std::vector<GroundedPair> train_pairs;
  PairInductionStats pair_stats;
};

// Also points `runner` at the world, the seed pairs, the items and `options`.
Status Prepare(const dialog::AgentModel& base, std::shared_ptr<const world::World> world_ptr,
               const Conversations& conversations, const RetrainOptions& options, RetrainReport* r, Prepared* p,
               RoundRunner* runner) {
  const world::World& world = *world_ptr;
  SplitByWorker(conversations, options.validation_share, options.seed, &p->train, &p->validation);
  auto seed_pairs = parser::LoadTrainingPairs(world.paths().data_dir + "/parsing/parser_init_commands.txt");
  if (!seed_pairs.ok()) return seed_pairs.status();
  p->seed_pairs = std::move(*seed_pairs);
  p->items = base.config().items;
  if (options.progress) options.progress("concepts", 0, 1);
  p->held_out_concepts = base.concepts();
  p->concept_options = base.concepts().options();
  if (options.vote_target) p->concept_options.vote_target = *options.vote_target;
  p->held_out_concepts->set_options(p->concept_options);
  {
    std::lock_guard<std::mutex> lock(base.parse_mutex());
    GDA_ASSIGN_OR_RETURN(p->held_out, base.CopyParserModel());
  }
  GDA_RETURN_IF_ERROR(LearnConcepts(p->train, world.office(), p->held_out.lexicon.get(), &*p->held_out_concepts, r,
                                    options.labels_already_learnt));
  runner->world = world_ptr.get();
  runner->vectors = base.word_vectors();
  runner->seed_pairs = &p->seed_pairs;
  runner->items = &p->items;
  runner->options = &options;
  GDA_RETURN_IF_ERROR(LearnDescriptions(p->held_out, p->train, *runner, &*p->held_out_concepts, r));
  p->train_pairs = InducePairs(p->train.dialogs, &p->pair_stats);
  return Status::Ok();
}

// What a shard's search depends on, hashed: a merge takes only partials of its own run.
std::string RunFingerprint(const dialog::AgentModel& base, const Prepared& p, const RetrainOptions& o) {
  Sha256Stream h;
  auto add = [&h](const std::string& s) { h.Update(s); h.Update(std::string(1, '\0')); };
  add(base.id());
  add(std::to_string(o.seed));
  add(std::to_string(o.validation_share));
  add(std::to_string(o.search.k) + "/" + std::to_string(o.search.cell_beam) + "/" + std::to_string(o.search.max_millis) +
      "/" + std::to_string(o.search.near_top) + "/" + std::to_string(static_cast<int>(o.search.construct)));
  add(std::to_string(o.max_entry_constants));
  add(o.vote_target ? std::to_string(static_cast<int>(*o.vote_target)) : "base");
  for (const std::string& phase : o.labels_already_learnt) add(phase);
  add(std::to_string(p.train.labels.size()) + "/" + std::to_string(p.train.synonymy.size()));
  add(std::to_string(p.held_out.lexicon->entries().size()));
  for (const GroundedPair& g : p.train_pairs) add(g.utterance + "\t" + g.category + "\t" + g.denotation + "\t" + g.worker + "\t" + g.task);
  return ToHex(h.Finish());
}

}  // namespace

Result<PartialSearch> SearchFirstRoundShard(const dialog::AgentModel& base, std::shared_ptr<const world::World> world,
                                            const Conversations& conversations, const RetrainOptions& options,
                                            int shard, int shards) {
  if (shards < 1 || shard < 0 || shard >= shards)
    return Status::InvalidArgument("shard " + std::to_string(shard) + " of " + std::to_string(shards) +
                                   ": give i/N with 0 <= i < N");
  RetrainReport r;
  Prepared p;
  RoundRunner runner;
  GDA_RETURN_IF_ERROR(Prepare(base, world, conversations, options, &r, &p, &runner));
  PartialSearch part;
  part.shard = shard;
  part.shards = shards;
  part.pairs = static_cast<int>(p.train_pairs.size());
  part.inputs = RunFingerprint(base, p, options);
  std::vector<GroundedPair> mine;
  std::vector<int> index;
  for (size_t i = shard; i < p.train_pairs.size(); i += shards) {
    mine.push_back(p.train_pairs[i]);
    index.push_back(static_cast<int>(i));
  }
  runner.concepts = &*p.held_out_concepts;
  auto similarity = runner.Similarity(p.held_out);
  auto found = SearchLatentForms(runner.Searching(p.held_out, similarity.get()), mine, options.search, &part.stats);
  if (!found.ok()) return found.status();
  for (size_t j = 0; j < found->size(); ++j)
    if ((*found)[j]) part.found.push_back({index[j], std::move(*(*found)[j])});
  return part;
}

nlohmann::json RetrainReport::ToJson() const {
  nlohmann::json rounds_j = nlohmann::json::array();
  for (const RoundFigures& r : rounds)
    rounds_j.push_back({{"round", r.round},
                        {"pairs_found", r.pairs_found},
                        {"induced_entries", r.induced_entries},
                        {"validation", r.validation.ToJson()},
                        {"against_chosen",
                         {{"better", r.against_chosen.better},
                          {"worse", r.against_chosen.worse},
                          {"sign_test_p", r.against_chosen.p}}},
                        {"new_words_validation", r.new_words_validation.ToJson()}});
  nlohmann::json syn = nlohmann::json::array();
  for (const auto& [w, n] : synonyms) syn.push_back({w, n});
  nlohmann::json concepts_j = nlohmann::json::array();
  for (const WordConcept& w : word_concepts) {
    nlohmann::json j = {{"word", w.word}, {"concept", w.concept}};
    if (!w.induced.empty()) j["induced"] = w.induced;
    if (w.object >= 0) j["described"] = {{"object", w.object}, {"workers", w.workers}, {"uses", w.uses}};
    concepts_j.push_back(std::move(j));
  }
  return {{"dialogs", dialogs},
          {"succeeded", succeeded},
          {"workers", workers},
          {"validation_workers", validation_workers},
          {"pairs", pairs},
          {"pairs_found", pairs_found},
          {"contradictions_dropped", contradictions},
          {"label_votes", label_votes},
          {"descriptions", {{"read", descriptions_read}, {"objects", described_objects}}},
          {"labelled_predicates", labelled_predicates},
          {"predicates", predicates},
          {"new_words", new_words},
          {"synonyms", syn},
          {"word_concepts", concepts_j},
          {"not_property_words", not_property_words},
          {"lexical_entries", {{"before", lexical_entries_before}, {"after", lexical_entries_after}}},
          {"rounds", rounds_j},
          {"chosen_round", chosen_round},
          {"chosen_new_words_only", chosen_new_words_only},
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
  Prepared p;
  RoundRunner runner;
  GDA_RETURN_IF_ERROR(Prepare(base, world, conversations, options, &r, &p, &runner));
  const Conversations& validation = p.validation;
  if (options.first_round) {
    const std::string inputs = RunFingerprint(base, p, options);
    for (const PartialSearch& part : *options.first_round)
      if (part.inputs != inputs || part.pairs != static_cast<int>(p.train_pairs.size()))
        return Status::InvalidArgument("shard " + std::to_string(part.shard) + "/" + std::to_string(part.shards) +
                                       " was searched for other inputs (base, phases, seed or search options "
                                       "differ, or conversations changed since)");
  }
  r.workers = static_cast<int>(Workers(conversations).size());
  r.validation_workers = static_cast<int>(Workers(validation).size());
  r.lexical_entries_before = static_cast<int>(base.lexicon().entries().size());
  r.parent = Validate(base, validation);  // takes the base's parse lock

  // The held-out model: learnt from the training workers only, scored on the rest.
  parser::ParserModel& held_out = p.held_out;
  perception::ConceptStore& held_out_concepts = *p.held_out_concepts;
  const perception::ConceptModelOptions& concept_options = p.concept_options;
  const PairInductionStats& pair_stats = p.pair_stats;
  const std::vector<GroundedPair>& train_pairs = p.train_pairs;
  r.dialogs = pair_stats.dialogs;
  r.succeeded = pair_stats.succeeded;
  r.pairs = pair_stats.pairs;
  r.contradictions = pair_stats.contradictions;
  parser::ParserModel best;
  int best_round = 0, last_found = 0;
  if (options.parser) {
    runner.concepts = &held_out_concepts;
    GDA_RETURN_IF_ERROR(runner.Run(options.epochs, train_pairs, &validation.dialogs, &held_out, &r.rounds, &best,
                                   &best_round, &last_found, options.first_round, &r.chosen_new_words_only));
    r.chosen_round = best_round;
    r.pairs_found = best_round > 0 ? r.rounds[best_round].pairs_found : 0;
  } else {
    best = std::move(held_out);
  }
  // The words workers said describe no object are not asked about again (not
  // for Trained*, which learns concepts only); concepts the round learnt
  // ("soda", though some said no) stay words to learn.
  auto config_with = [&](const perception::ConceptStore& concepts) {
    dialog::AgentConfig config = base.config();
    if (!options.parser) return config;
    std::lock_guard<std::mutex> lock(base.parse_mutex());  // the lexicon is read
    for (const std::string& w : NotPropertyWords(conversations, base.lexicon(), concepts))
      config.not_property_words.insert(w);
    r.not_property_words.assign(config.not_property_words.begin(), config.not_property_words.end());
    return config;
  };
  auto agent = dialog::AgentModel::FromParts(world, std::move(best), held_out_concepts,
                                             config_with(held_out_concepts), runner.vectors != nullptr);
  if (!agent.ok()) return agent.status();
  r.validation = Validate(**agent, validation);
  r.promotable = r.validation.NoWorseThan(r.parent);

  // What the returned agent learnt from every worker, in place of the validated agent's counts.
  auto report_learnt = [&r](const RetrainReport& all) {
    r.label_votes = all.label_votes;
    r.descriptions_read = all.descriptions_read;
    r.described_objects = all.described_objects;
    r.labelled_predicates = all.labelled_predicates;
    r.predicates = all.predicates;
    r.new_words = all.new_words;
    r.synonyms = all.synonyms;
    r.word_concepts = all.word_concepts;
  };
  // Concept models from every worker's votes and descriptions, the new words
  // joining `model`'s lexicon as the training workers' did.
  auto learn_concepts_from_all = [&](parser::ParserModel& model, perception::ConceptStore* concepts,
                                     RetrainReport* all) -> Status {
    *concepts = base.concepts();
    concepts->set_options(concept_options);
    GDA_RETURN_IF_ERROR(LearnConcepts(conversations, world->office(), model.lexicon.get(), concepts, all,
                                      options.labels_already_learnt));
    if (options.word_concepts) {
      const std::set<std::string> names = dialog::NameWords(world->office());
      std::lock_guard<std::mutex> lock(base.parse_mutex());  // the base lexicon is read
      auto may_name = [&](const std::string& w) { return !names.count(w) && !ClosedClass(w); };
      all->word_concepts = InducedPropertyWords(base.lexicon(), model, *concepts, may_name);
      if (!all->word_concepts.empty()) {
        GDA_ASSIGN_OR_RETURN(model, WithWordConcepts(model, &all->word_concepts, concepts));
      }
      // After the induced ones: "pills" spells the concept "pill" became.
      std::vector<WordConcept> described = DescribedNewWords(
          InducePairs(DialogsToLearn(conversations, options), nullptr), *model.lexicon, *concepts, may_name);
      if (!described.empty()) {
        GDA_ASSIGN_OR_RETURN(model, WithWordConcepts(model, &described, concepts));
      }
      all->word_concepts.insert(all->word_concepts.end(), described.begin(), described.end());
    }
    return LearnDescriptions(model, conversations, runner, concepts, all);
  };
  // The agent returned becomes `model` with `concepts`.
  auto become = [&](parser::ParserModel model, perception::ConceptStore concepts, const RetrainReport& all) -> Status {
    dialog::AgentConfig config = config_with(concepts);
    auto made = dialog::AgentModel::FromParts(world, std::move(model), std::move(concepts), config,
                                              runner.vectors != nullptr);
    if (!made.ok()) return made.status();
    agent = std::move(made);
    report_learnt(all);
    return Status::Ok();
  };
  if (!options.refit && options.concepts_from_every_worker && options.validation_share > 0) {
    // The validated parser with concept models learnt from every worker (see RetrainOptions).
    RetrainReport all;
    perception::ConceptStore all_concepts = base.concepts();
    parser::ParserModel model;
    {
      std::lock_guard<std::mutex> lock((*agent)->parse_mutex());
      GDA_ASSIGN_OR_RETURN(model, (*agent)->CopyParserModel());
    }
    GDA_RETURN_IF_ERROR(learn_concepts_from_all(model, &all_concepts, &all));
    GDA_RETURN_IF_ERROR(become(std::move(model), std::move(all_concepts), all));
  }
  if (options.refit && options.validation_share > 0) {
    // Every worker's conversations, the chosen number of rounds; not validated.
    RetrainReport all;
    parser::ParserModel final_model;
    perception::ConceptStore final_concepts = base.concepts();
    {
      std::lock_guard<std::mutex> lock(base.parse_mutex());
      GDA_ASSIGN_OR_RETURN(final_model, base.CopyParserModel());
    }
    GDA_RETURN_IF_ERROR(learn_concepts_from_all(final_model, &final_concepts, &all));
    if (options.parser && best_round > 0) {
      runner.concepts = &final_concepts;
      std::vector<RoundFigures> refit_rounds;
      parser::ParserModel unused;
      int unused_round = 0;
      GDA_ASSIGN_OR_RETURN(parser::ParserModel refit_base, final_model.Clone());
      GDA_RETURN_IF_ERROR(runner.Run(best_round, InducePairs(conversations.dialogs, nullptr), nullptr, &final_model,
                                     &refit_rounds, &unused, &unused_round, &last_found));
      if (r.chosen_new_words_only) {
        GDA_ASSIGN_OR_RETURN(final_model, WithNewWords(refit_base, final_model));
      }
    }
    GDA_RETURN_IF_ERROR(become(std::move(final_model), std::move(final_concepts), all));
  }
  r.lexical_entries_after = static_cast<int>((*agent)->lexicon().entries().size());
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return std::move(*agent);
}

}  // namespace gda::learning
