// ConceptStore's model file: JSON, so a snapshot can be read and diffed.
// Version 2 added the weighting "pair_boost" and the options boost_gain and
// boost_threshold; version 3 the combination "average_ranks", the classifier
// "trial_ridge", the kernel "mixed" and the options ridges, vote_target and
// prior_threshold; version 4 the descriptions per predicate ("described":
// [[oidx, workers], ...], absent when none); version 5 the workers who described
// each object with any word ("describers": [[oidx, workers], ...]). Older files read the
// same: an absent option takes the value the older version always used, not
// today's default.
// {"magic": "gda-concepts", "version": 3, "options": {...}, "contexts": [...],
//  "predicates": {"yellow": {"labels": [[oidx, pos, neg], ...], "trained": true,
//                 "weights": [...], "confidence": [[oidx, c], ...]}, ...},
//  "synonyms": {"word": "predicate", ...}}
// One line, compact. Doubles round-trip exactly through nlohmann's shortest representation.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "agent/perception/concept_store.h"

namespace gda::perception {
namespace {

using nlohmann::json;

template <typename E>
Result<E> ParseEnum(const json& j, const char* key, std::initializer_list<E> values) {
  if (!j.contains(key)) return values.begin()[0];
  std::string s = j.at(key).get<std::string>();
  for (E v : values)
    if (ToString(v) == s) return v;
  return Status::InvalidArgument(std::string("unknown value '") + s + "' for option " + key);
}

json OptionsToJson(const ConceptModelOptions& o) {
  return {{"classifier", ToString(o.classifier)}, {"kernel", ToString(o.kernel)},
          {"weighting", ToString(o.weighting)},   {"combination", ToString(o.combination)},
          {"weight_power", o.weight_power},       {"ridge", o.ridge},
          {"class_balanced", o.class_balanced},   {"score_scale", o.score_scale},
          {"boost_gain", o.boost_gain},           {"boost_threshold", o.boost_threshold},
          {"ridges", o.ridges},                   {"vote_target", ToString(o.vote_target)},
          {"prior_threshold", o.prior_threshold},   {"vote_pseudocount", o.vote_pseudocount}};
}

// `version` picks the values of absent options: those that file version wrote
// implicitly (version 1 and 2: one ridge, majority votes).
Result<ConceptModelOptions> OptionsFromJson(const json& j, int version) {
  ConceptModelOptions o;
  if (version < 3) o.ridges.clear(), o.vote_target = VoteTarget::kMajority, o.prior_threshold = false;
  auto classifier = ParseEnum(j, "classifier", {Classifier::kKernelRidge, Classifier::kLinearSvm, Classifier::kTrialRidge});
  auto kernel = ParseEnum(j, "kernel", {Kernel::kLinear, Kernel::kRbf, Kernel::kMixed});
  auto weighting = ParseEnum(j, "weighting", {ContextWeighting::kCorrelation, ContextWeighting::kKappa,
                                              ContextWeighting::kAuc, ContextWeighting::kUniform,
                                              ContextWeighting::kPairBoost});
  auto combination = ParseEnum(j, "combination", {Combination::kAverageScores, Combination::kSumKernels,
                                                  Combination::kAverageRanks});
  auto vote_target = ParseEnum(j, "vote_target", {o.vote_target, VoteTarget::kMajority, VoteTarget::kMargin,
                                                  VoteTarget::kSoft, VoteTarget::kRelative,
                                                  VoteTarget::kRelativeSoft, VoteTarget::kSoftOrRelative});
  if (!classifier.ok()) return classifier.status();
  if (!kernel.ok()) return kernel.status();
  if (!weighting.ok()) return weighting.status();
  if (!combination.ok()) return combination.status();
  if (!vote_target.ok()) return vote_target.status();
  o.classifier = *classifier;
  o.kernel = *kernel;
  o.weighting = *weighting;
  o.combination = *combination;
  o.vote_target = *vote_target;
  o.prior_threshold = j.value("prior_threshold", o.prior_threshold);
  // Absent in files written before it: every object weighed the same.
  o.vote_pseudocount = j.value("vote_pseudocount", 0.0);
  if (!(o.vote_pseudocount >= 0)) return Status::InvalidArgument("option vote_pseudocount must be >= 0");
  if (j.contains("ridges")) o.ridges = j.at("ridges").get<std::vector<double>>();
  o.weight_power = j.value("weight_power", o.weight_power);
  o.ridge = j.value("ridge", o.ridge);
  o.class_balanced = j.value("class_balanced", o.class_balanced);
  o.score_scale = j.value("score_scale", o.score_scale);
  o.boost_gain = j.value("boost_gain", o.boost_gain);
  o.boost_threshold = j.value("boost_threshold", o.boost_threshold);
  return o;
}

}  // namespace

std::string ToString(Kernel k) { return k == Kernel::kLinear ? "linear" : k == Kernel::kRbf ? "rbf" : "mixed"; }
std::string ToString(Classifier c) {
  switch (c) {
    case Classifier::kKernelRidge: return "kernel_ridge";
    case Classifier::kTrialRidge: return "trial_ridge";
    case Classifier::kLinearSvm: return "linear_svm";
  }
  return "kernel_ridge";
}
std::string ToString(ContextWeighting w) {
  switch (w) {
    case ContextWeighting::kKappa: return "kappa";
    case ContextWeighting::kAuc: return "auc";
    case ContextWeighting::kUniform: return "uniform";
    case ContextWeighting::kCorrelation: return "correlation";
    case ContextWeighting::kPairBoost: return "pair_boost";
  }
  return "correlation";
}
std::string ToString(Combination c) {
  switch (c) {
    case Combination::kAverageScores: return "average_scores";
    case Combination::kSumKernels: return "sum_kernels";
    case Combination::kAverageRanks: return "average_ranks";
  }
  return "average_scores";
}
Result<VoteTarget> ParseVoteTarget(const std::string& name) {
  for (VoteTarget v : {VoteTarget::kMajority, VoteTarget::kMargin, VoteTarget::kSoft, VoteTarget::kRelative,
                       VoteTarget::kRelativeSoft, VoteTarget::kSoftOrRelative})
    if (ToString(v) == name) return v;
  return Status::InvalidArgument("unknown vote target '" + name + "'");
}

std::string ToString(VoteTarget v) {
  switch (v) {
    case VoteTarget::kMajority: return "majority";
    case VoteTarget::kMargin: return "margin";
    case VoteTarget::kSoft: return "soft";
    case VoteTarget::kRelative: return "relative";
    case VoteTarget::kRelativeSoft: return "relative_soft";
    case VoteTarget::kSoftOrRelative: return "soft_or_relative";
  }
  return "majority";
}

Status ConceptStore::Save(const std::string& path) const {
  json contexts = json::array();
  for (const ContextFeatures& c : cache_->contexts()) contexts.push_back(c.name);
  json predicates = json::object();
  for (const auto& [word, model] : models_) {
    json labels = json::array();
    for (const auto& [oidx, v] : model->labels()) labels.push_back({oidx, v.positive, v.negative});
    json confidence = json::array();
    for (const auto& [oidx, c] : model->classifier_confidence()) confidence.push_back({oidx, c});
    predicates[word] = {{"labels", labels},
                        {"trained", model->trained()},
                        {"weights", model->context_weights()},
                        {"confidence", confidence}};
    if (!model->descriptions().empty()) {
      json described = json::array();
      for (const auto& [oidx, n] : model->descriptions()) described.push_back({oidx, n});
      predicates[word]["described"] = described;
    }
  }
  json doc = {{"magic", kMagic},        {"version", kVersion},     {"options", OptionsToJson(options_)},
              {"contexts", contexts},   {"predicates", predicates}, {"synonyms", synonyms_}};
  if (!describers_.empty()) {
    json describers = json::array();
    for (const auto& [oidx, n] : describers_) describers.push_back({oidx, n});
    doc["describers"] = describers;
  }
  // Written beside the target and renamed, so a crash never leaves half a model.
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) return Status::IoError(tmp + ": cannot open for writing");
    out << doc.dump() << "\n";
    if (!out) return Status::IoError(tmp + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) return Status::IoError(path + ": cannot rename " + tmp);
  return Status::Ok();
}

Result<ConceptStore> ConceptStore::Load(const std::string& path, std::shared_ptr<const ContextCache> cache) {
  std::ifstream in(path);
  if (!in) return Status::IoError(path + ": cannot open file");
  json doc = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) return Status::Corruption(path + ": not a JSON concept-model file");
  if (doc.value("magic", "") != kMagic) return Status::Corruption(path + ": not a concept-model file (bad magic)");
  if (!doc.contains("version") || !doc["version"].is_number_integer())
    return Status::Corruption(path + ": missing version");
  int version = doc["version"].get<int>();
  if (version > kVersion)
    return Status::Unsupported(path + ": concept-model file version " + std::to_string(version) +
                               " is newer than this build reads (up to " + std::to_string(kVersion) + ")");
  try {
    auto options = OptionsFromJson(doc.value("options", json::object()), version);
    if (!options.ok()) return Status::Corruption(path + ": " + options.status().message());
    ConceptStore store(std::move(cache), *options);
    std::vector<std::string> contexts = doc.at("contexts").get<std::vector<std::string>>();
    std::vector<std::string> ours;
    for (const ContextFeatures& c : store.cache_->contexts()) ours.push_back(c.name);
    const bool same_contexts = contexts == ours;
    if (doc.contains("describers")) {  // before the predicates: their tables need it
      for (const json& d : doc.at("describers")) {
        const int oidx = d.at(0).get<int>(), workers = d.at(1).get<int>();
        if (store.cache_->Index(oidx) < 0 || workers < 1)
          return Status::Corruption(path + ": describers [" + std::to_string(oidx) + ", " + std::to_string(workers) +
                                    "]: an unknown object or fewer than 1 worker");
        store.describers_[oidx] = workers;
      }
    }
    for (const auto& [word, p] : doc.at("predicates").items()) {
      ConceptModel model;
      for (const json& l : p.at("labels")) {
        int oidx = l.at(0).get<int>();
        if (store.cache_->Index(oidx) < 0)
          return Status::Corruption(path + ": predicate '" + word + "' has a label for unknown object " + std::to_string(oidx));
        model.SetVotes(oidx, {l.at(1).get<int>(), l.at(2).get<int>()});
      }
      if (p.contains("described")) {
        std::map<int, int> described;
        for (const json& d : p.at("described")) {
          int oidx = d.at(0).get<int>();
          if (store.cache_->Index(oidx) < 0)
            return Status::Corruption(path + ": predicate '" + word + "' describes unknown object " + std::to_string(oidx));
          const int workers = d.at(1).get<int>();
          if (workers < 1)
            return Status::Corruption(path + ": predicate '" + word + "' describes object " + std::to_string(oidx) +
                                      " by " + std::to_string(workers) + " workers (at least 1)");
          described[oidx] = workers;
        }
        model.SetDescriptions(std::move(described), store.describers_);
      }
      if (same_contexts) {
        std::map<int, double> confidence;
        for (const json& c : p.at("confidence")) confidence[c.at(0).get<int>()] = c.at(1).get<double>();
        model.Restore(p.at("trained").get<bool>(), ours, p.at("weights").get<std::vector<double>>(),
                      std::move(confidence));
      } else {
        model.Train(*store.cache_, store.options_);  // features changed: relearn from the labels
      }
      store.models_[word] = std::make_shared<ConceptModel>(std::move(model));
    }
    const json synonyms = doc.value("synonyms", json::object());
    for (const auto& [word, of] : synonyms.items()) {
      std::string target = of.get<std::string>();
      if (!store.models_.count(target))
        return Status::Corruption(path + ": synonym '" + word + "' of unknown predicate '" + target + "'");
      store.synonyms_[word] = target;
    }
    return store;
  } catch (const json::exception& e) {
    // Wrong JSON types inside a well-formed file: a corrupt model, reported as a value.
    return Status::Corruption(path + ": malformed concept-model file: " + e.what());
  }
}

}  // namespace gda::perception
