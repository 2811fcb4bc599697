// A ConceptStore is the agent's perceptual vocabulary: one ConceptModel per
// predicate, synonyms that share a model ('X' means the same as 'Y'), online
// labels with a retrain in about a millisecond, batch training from a label
// file, and versioned save/load. It shares an immutable ContextCache (copying a
// store is cheap and gives an independent vocabulary, e.g. one per dialog).
// Not thread-safe to mutate; const methods may be called concurrently.
#ifndef GDA_AGENT_PERCEPTION_CONCEPT_STORE_H_
#define GDA_AGENT_PERCEPTION_CONCEPT_STORE_H_

#include <map>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "agent/perception/concept_model.h"
#include "agent/perception/context_cache.h"
#include "agent/perception/label_set.h"
#include "agent/util/status.h"

namespace gda::perception {

class ConceptStore {
 public:
  // File format written by Save(); Load() rejects files of a newer version.
  static constexpr const char* kMagic = "gda-concepts";
  static constexpr int kVersion = 5;  // 2: pair_boost weighting; 3: ridges, vote_target, average_ranks; 4: descriptions; 5: describers

  explicit ConceptStore(std::shared_ptr<const ContextCache> cache, ConceptModelOptions options = {});

  // Builds the cache from `objects` (standardised features of every context).
  static Result<ConceptStore> Create(const world::ObjectSet& objects, const ConceptModelOptions& options = {},
                                     const ContextCacheOptions& cache_options = {});

  // --- vocabulary ---
  // True when `word` is a predicate or a synonym of one.
  bool Has(const std::string& word) const;
  // The predicate whose model `word` uses (itself unless a synonym); "" if unknown.
  std::string Canonical(const std::string& word) const;
  // Creates an untrained predicate (a new word learnt in dialog). Error if the
  // word is already known or is not lower-case letters, '_' or '-'.
  Status AddPredicate(const std::string& word);
  // Makes `word` a synonym of `of`: they share of's model from now on. A word
  // that had its own model gives its labels to `of`, which is retrained.
  // Errors: `of` unknown, `word` == `of`'s canonical form, invalid word.
  Status AddSynonym(const std::string& word, const std::string& of);
  // Predicates with their own model (synonyms excluded), sorted.
  std::vector<std::string> Predicates() const;
  // The same predicates with their models, without copying the words (the dialog walks them per question).
  // A model is shared with copies of the store (every dialog copies the agent's:
  // ~5,000 map nodes each, copied and freed per dialog) until one of them changes it.
  using ModelPtr = std::shared_ptr<const ConceptModel>;
  const std::map<std::string, ModelPtr>& models() const { return models_; }
  const std::map<std::string, std::string>& synonyms() const { return synonyms_; }

  // --- labels and training ---
  // Records that `word` does (or does not) apply to `oidx` and, with `retrain`,
  // retrains that predicate (about 1 ms with 24 labelled objects). Errors: word
  // unknown (NotFound), object unknown (InvalidArgument).
  Status AddLabel(const std::string& word, int oidx, bool applies, bool retrain = true);
  // Adds every vote of `labels` to the store's (creating predicates as needed)
  // and retrains the predicates they touch, one thread per core.
  Status AddLabels(const LabelSet& labels);
  // The retrain job's call: for every predicate of `votes` (creating it if
  // new; a synonym's votes go to its predicate, summed with the predicate's
  // own), the store's votes become exactly `votes`' (objects absent there lose
  // their labels), then those predicates are retrained on `threads` threads
  // (0 = one per core). Predicates not in `votes` keep their labels and models.
  // All-or-nothing: on an error (invalid word, unknown object) nothing changes. About 0.1 s for 80 predicates from
  // 24 objects' votes on 2 cores.
  Status SetVotes(const LabelSet& votes, int threads = 0);
  // Replaces every predicate's descriptions (see ConceptModel::SetDescriptions)
  // by `described`: word (a synonym counts for its predicate) -> oidx -> workers.
  // All-or-nothing: an unknown word or object changes nothing.
  // `describers`: oidx -> workers who described it with any word (kept unless given).
  Status SetDescriptions(const std::map<std::string, std::map<int, int>>& described,
                         std::optional<std::map<int, int>> describers = std::nullopt);
  const std::map<int, int>& describers() const { return describers_; }
  // Retrains one predicate / all predicates from their labels (all on
  // `threads` threads, 0 = one per core).
  Status Train(const std::string& word);
  void TrainAll(int threads = 0);

  // --- queries ---
  // Confidence in [0, 1] that `word` applies to `oidx` (see ConceptModel);
  // 0.5 for an unknown word or object.
  double Confidence(const std::string& word, int oidx) const;
  bool Decision(const std::string& word, int oidx) const { return Confidence(word, oidx) > 0.5; }
  // The model behind `word` (following synonyms), or nullptr.
  const ConceptModel* Find(const std::string& word) const;

  // --- persistence ---
  // Writes labels, synonyms, options and the trained state as JSON with a magic
  // and version. Load() restores identical confidences; a file whose contexts
  // differ from `cache`'s has its models retrained from its labels.
  Status Save(const std::string& path) const;
  static Result<ConceptStore> Load(const std::string& path, std::shared_ptr<const ContextCache> cache);

  const ConceptModelOptions& options() const { return options_; }
  // New options, used from the next training of each predicate on (the
  // retrain job sets them before it trains every labelled predicate).
  void set_options(const ConceptModelOptions& options) { options_ = options; }
  const ContextCache& cache() const { return *cache_; }
  std::shared_ptr<const ContextCache> shared_cache() const { return cache_; }

 private:
  ConceptModel* MutableFind(const std::string& word);
  // The model `p` holds, made this store's own first (cloned while shared, created when null).
  static ConceptModel& Own(ModelPtr& p);
  std::map<std::string, ModelPtr>::const_iterator FindEntry(const std::string& word) const;
  void TrainMany(const std::vector<ConceptModel*>& models, int threads);

  std::shared_ptr<const ContextCache> cache_;
  ConceptModelOptions options_;
  std::map<std::string, ModelPtr> models_;           // predicate -> model (copy on write)
  std::map<std::string, std::string> synonyms_;      // word -> predicate
  std::map<int, int> describers_;                    // oidx -> workers who described it (descriptions)
};

// The options as JSON and back (for model files and --help); unknown enum names
// are InvalidArgument errors.
std::string ToString(Kernel k);
std::string ToString(Classifier c);
std::string ToString(ContextWeighting w);
std::string ToString(Combination c);
std::string ToString(VoteTarget v);
Result<VoteTarget> ParseVoteTarget(const std::string& name);

}  // namespace gda::perception

#endif  // GDA_AGENT_PERCEPTION_CONCEPT_STORE_H_
