#include "agent/perception/concept_store.h"

#include <algorithm>
#include <cctype>
#include <atomic>
#include <set>
#include <thread>
#include <utility>

namespace gda::perception {
namespace {

bool ValidWord(const std::string& word) {
  return !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

}  // namespace

ConceptStore::ConceptStore(std::shared_ptr<const ContextCache> cache, ConceptModelOptions options)
    : cache_(std::move(cache)), options_(options) {}

Result<ConceptStore> ConceptStore::Create(const world::ObjectSet& objects, const ConceptModelOptions& options,
                                          const ContextCacheOptions& cache_options) {
  auto cache = ContextCache::Build(objects, cache_options);
  if (!cache.ok()) return cache.status();
  return ConceptStore(std::make_shared<const ContextCache>(std::move(*cache)), options);
}

bool ConceptStore::Has(const std::string& word) const { return models_.count(word) || synonyms_.count(word); }

std::string ConceptStore::Canonical(const std::string& word) const {
  if (models_.count(word)) return word;
  auto it = synonyms_.find(word);
  return it == synonyms_.end() ? "" : it->second;
}

Status ConceptStore::AddPredicate(const std::string& word) {
  if (!ValidWord(word)) return Status::InvalidArgument("predicate '" + word + "' must be lower-case letters, '_' or '-'");
  if (Has(word)) return Status::InvalidArgument("predicate '" + word + "' already exists");
  models_[word] = std::make_shared<ConceptModel>();
  return Status::Ok();
}

Status ConceptStore::AddSynonym(const std::string& word, const std::string& of) {
  if (!ValidWord(word)) return Status::InvalidArgument("word '" + word + "' must be lower-case letters, '_' or '-'");
  std::string target = Canonical(of);
  if (target.empty()) return Status::NotFound("unknown predicate '" + of + "'");
  if (target == word) return Status::InvalidArgument("'" + word + "' cannot be a synonym of itself");
  auto own = models_.find(word);
  if (own != models_.end()) {
    // The word had its own model: its labels now count for the shared one, and
    // any synonyms of the word follow it.
    ConceptModel& shared = Own(models_[target]);
    for (const auto& [oidx, v] : own->second->labels()) {
      LabelVotes sum = v;
      auto it = shared.labels().find(oidx);
      if (it != shared.labels().end()) sum.positive += it->second.positive, sum.negative += it->second.negative;
      shared.SetVotes(oidx, sum);
    }
    models_.erase(own);
    for (auto& [alias, canonical] : synonyms_)
      if (canonical == word) canonical = target;
    shared.Train(*cache_, options_);
  }
  synonyms_[word] = target;
  return Status::Ok();
}

std::vector<std::string> ConceptStore::Predicates() const {
  std::vector<std::string> out;
  for (const auto& [word, model] : models_) out.push_back(word);
  return out;
}

// Find and MutableFind look a predicate up once (the dialog's per-turn case);
// Canonical() would copy the word and look it up twice. A synonym, or an unknown
// word (""), is then looked up as Canonical() gives it.
std::map<std::string, ConceptStore::ModelPtr>::const_iterator ConceptStore::FindEntry(const std::string& word) const {
  if (auto own = models_.find(word); own != models_.end()) return own;
  auto syn = synonyms_.find(word);
  return models_.find(syn == synonyms_.end() ? std::string() : syn->second);
}

ConceptModel* ConceptStore::MutableFind(const std::string& word) {
  auto it = FindEntry(word);
  if (it == models_.end()) return nullptr;
  return &Own(models_.erase(it, it)->second);  // (erase of an empty range: the mutable iterator)
}

const ConceptModel* ConceptStore::Find(const std::string& word) const {
  auto it = FindEntry(word);
  return it == models_.end() ? nullptr : it->second.get();
}

ConceptModel& ConceptStore::Own(ModelPtr& p) {
  if (!p) p = std::make_shared<ConceptModel>();
  else if (p.use_count() > 1) p = std::make_shared<ConceptModel>(*p);
  // Every model is made non-const (make_shared<ConceptModel>) and this store is its only holder now.
  return const_cast<ConceptModel&>(*p);
}

Status ConceptStore::AddLabel(const std::string& word, int oidx, bool applies, bool retrain) {
  ConceptModel* model = MutableFind(word);
  if (!model) return Status::NotFound("unknown predicate '" + word + "'");
  if (cache_->Index(oidx) < 0) return Status::InvalidArgument("unknown object " + std::to_string(oidx));
  model->AddLabel(oidx, applies);
  if (retrain) model->Train(*cache_, options_);
  return Status::Ok();
}

Status ConceptStore::AddLabels(const LabelSet& labels) {
  std::set<std::string> touched;
  for (const auto& [word, objects] : labels.votes) {
    if (!Has(word)) GDA_RETURN_IF_ERROR(AddPredicate(word));
    ConceptModel* model = MutableFind(word);
    for (const auto& [oidx, v] : objects) {
      if (cache_->Index(oidx) < 0) return Status::InvalidArgument("unknown object " + std::to_string(oidx));
      LabelVotes sum = v;
      auto it = model->labels().find(oidx);
      if (it != model->labels().end()) sum.positive += it->second.positive, sum.negative += it->second.negative;
      model->SetVotes(oidx, sum);
    }
    touched.insert(Canonical(word));
  }
  std::vector<ConceptModel*> models;
  for (const std::string& word : touched) models.push_back(&Own(models_[word]));
  TrainMany(models, /*threads=*/0);
  return Status::Ok();
}

Status ConceptStore::Train(const std::string& word) {
  ConceptModel* model = MutableFind(word);
  if (!model) return Status::NotFound("unknown predicate '" + word + "'");
  model->Train(*cache_, options_);
  return Status::Ok();
}

void ConceptStore::TrainMany(const std::vector<ConceptModel*>& models, int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min<int>(threads, static_cast<int>(models.size()));
  // Models are independent and read only the shared, immutable cache.
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next++) < models.size();) models[i]->Train(*cache_, options_);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

void ConceptStore::TrainAll(int threads) {
  std::vector<ConceptModel*> all;
  for (auto& [word, model] : models_) all.push_back(&Own(model));
  TrainMany(all, threads);
}

Status ConceptStore::SetVotes(const LabelSet& votes, int threads) {
  // Check everything first, so that an error leaves the store as it was.
  std::map<std::string, std::map<int, LabelVotes>> merged;  // canonical predicate -> votes
  std::set<std::string> fresh;
  for (const auto& [word, objects] : votes.votes) {
    if (!ValidWord(word)) return Status::InvalidArgument("predicate '" + word + "' must be lower-case letters, '_' or '-'");
    for (const auto& [oidx, v] : objects)
      if (cache_->Index(oidx) < 0) return Status::InvalidArgument("unknown object " + std::to_string(oidx));
    std::string target = Has(word) ? Canonical(word) : word;
    if (!Has(word)) fresh.insert(word);
    auto& sum = merged[target];
    for (const auto& [oidx, v] : objects) {
      LabelVotes& s = sum[oidx];
      s.positive += v.positive, s.negative += v.negative;
    }
  }
  std::vector<ConceptModel*> touched;
  for (auto& [word, objects] : merged) {
    ConceptModel& model = Own(models_[word]);  // creates the fresh ones
    std::vector<int> old;
    for (const auto& [oidx, v] : model.labels()) old.push_back(oidx);
    for (int oidx : old) model.SetVotes(oidx, {});
    for (const auto& [oidx, v] : objects) model.SetVotes(oidx, v);
    touched.push_back(&model);
  }
  TrainMany(touched, threads);
  return Status::Ok();
}

Status ConceptStore::SetDescriptions(const std::map<std::string, std::map<int, int>>& described,
                                     std::optional<std::map<int, int>> describers) {
  if (describers)
    for (const auto& [oidx, n] : *describers) {
      if (cache_->Index(oidx) < 0) return Status::InvalidArgument("unknown object " + std::to_string(oidx));
      if (n < 1) return Status::InvalidArgument("a describer count is at least one worker");
    }
  std::map<std::string, std::map<int, int>> merged;  // canonical predicate -> oidx -> workers
  for (const auto& [word, objects] : described) {
    if (!Has(word)) return Status::NotFound("no predicate '" + word + "' to describe objects with");
    for (const auto& [oidx, n] : objects) {
      if (cache_->Index(oidx) < 0) return Status::InvalidArgument("unknown object " + std::to_string(oidx));
      if (n < 1) return Status::InvalidArgument("a description counts at least one worker");
      merged[Canonical(word)][oidx] += n;
    }
  }
  if (describers) describers_ = std::move(*describers);
  for (auto& [word, model] : models_) {
    auto it = merged.find(word);
    Own(model).SetDescriptions(it == merged.end() ? std::map<int, int>{} : it->second, describers_);
  }
  return Status::Ok();
}

double ConceptStore::Confidence(const std::string& word, int oidx) const {
  const ConceptModel* model = Find(word);
  return model ? model->Confidence(oidx) : 0.5;
}

}  // namespace gda::perception
