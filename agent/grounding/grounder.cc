#include "agent/grounding/grounder.h"

#include <algorithm>
#include <map>
#include <unordered_map>

#include "agent/util/strings.h"

namespace gda::grounding {

using semantics::ConstId;
using semantics::TermId;
using semantics::TermKind;
using semantics::TypeId;
using semantics::VarId;

// A distribution over atoms (rooms, people, objects), weights summing to 1.
using AtomDist = std::vector<std::pair<ConstId, double>>;

// The state of one Ground() call: the pool, the variables bound so far, and
// memos for closed subterms (an inner "the lounge" is grounded once).
class GroundingRun {
 public:
  GroundingRun(const Grounder& g, semantics::TermPool* pool)
      : g_(g), pool_(*pool), types_(pool->types()), item_type_(pool->types().Atomic("i")),
        action_type_(pool->types().Atomic("a")) {}

  Result<std::vector<Grounding>> Top(TermId t) {
    std::vector<Grounding> out;
    TypeId type = pool_.type(t);
    if (type == types_.truth()) {
      double p = Truth(t);
      if (!error_.ok()) return error_;
      out.push_back({{Denotation::Kind::kTruth, -1, {}, true}, p});
      out.push_back({{Denotation::Kind::kTruth, -1, {}, false}, 1 - p});
    } else if (IsPredicateType(type)) {
      for (auto [atom, w] : Select(t)) out.push_back({{Denotation::Kind::kAtom, atom, {}, false}, w});
    } else if (IsAction(t)) {
      Actions(t, &out);
    } else {
      for (auto [atom, w] : Entity(t)) out.push_back({{Denotation::Kind::kAtom, atom, {}, false}, w});
    }
    if (!error_.ok()) return error_;
    out.erase(std::remove_if(out.begin(), out.end(),
                             [&](const Grounding& gr) { return gr.confidence < g_.options_.min_confidence; }),
              out.end());
    double total = 0;
    for (const Grounding& gr : out) total += gr.confidence;
    for (Grounding& gr : out) gr.confidence /= total;
    std::stable_sort(out.begin(), out.end(), [](const Grounding& a, const Grounding& b) { return a.confidence > b.confidence; });
    return out;
  }

 private:
  bool IsPredicateType(TypeId t) const {
    return types_.IsFunction(t) && !types_.IsFunction(types_.Arg(t)) && types_.Ret(t) == types_.truth();
  }

  // An action: an application whose head constant has a type ending in 'a'.
  bool IsAction(TermId t) const {
    return pool_.kind(t) == TermKind::kApply && pool_.type(t) == action_type_ &&
           pool_.kind(pool_.child(t, 0)) == TermKind::kConstant;
  }

  void Fail(const std::string& why) {
    if (error_.ok()) error_ = Status::InvalidArgument("cannot ground: " + why);
  }

  std::vector<ConstId> Domain(TypeId type) {
    if (type == item_type_) return g_.item_atoms_;
    auto it = domains_.find(type);
    if (it != domains_.end()) return it->second;
    std::vector<ConstId> atoms;
    for (size_t c = 0; c < g_.ontology_->size(); ++c)
      if (g_.ontology_->constant(static_cast<ConstId>(c)).type == type) atoms.push_back(static_cast<ConstId>(c));
    return domains_[type] = atoms;
  }

  // The atoms satisfying predicate `pred` (a lambda after canonicalisation), weighted by confidence.
  AtomDist Select(TermId pred) {
    if (pool_.IsClosed(pred)) {
      if (auto it = select_memo_.find(pred); it != select_memo_.end()) return it->second;
    }
    AtomDist out;
    if (pool_.kind(pred) != TermKind::kLambda) {
      Fail("a predicate that is not an abstraction");
      return out;
    }
    VarId v = pool_.binder(pred);
    double total = 0;
    for (ConstId atom : Domain(pool_.binder_type(pred))) {
      env_.push_back({v, atom});
      double w = Truth(pool_.body(pred));
      env_.pop_back();
      if (w > 0) {
        out.push_back({atom, w});
        total += w;
      }
    }
    if (out.size() > 1) total = PreferFarthest(pool_.body(pred), v, &out);
    for (auto& [atom, w] : out) w /= total;
    if (pool_.IsClosed(pred)) select_memo_[pred] = out;
    return out;
  }

  // How much more a choice weighs the room farthest the way a half names.
  static constexpr double kFarthestWeight = 3;

  // Reweighs the candidates of a choice whose description says a half of the
  // map of its variable `v` (a conjunct east(v)): those farthest that way
  // weigh kFarthestWeight times more. Returns the new total weight.
  double PreferFarthest(TermId body, VarId v, AtomDist* out) {
    std::vector<TermId> conjuncts = {body};
    for (size_t i = 0; i < conjuncts.size(); ++i) {
      const TermId c = conjuncts[i];
      if (pool_.kind(c) == TermKind::kAnd) {
        for (uint32_t k = 0; k < pool_.child_count(c); ++k) conjuncts.push_back(pool_.child(c, k));
        continue;
      }
      if (pool_.kind(c) != TermKind::kApply || pool_.child_count(c) != 2) continue;
      const TermId head = pool_.child(c, 0), arg = pool_.child(c, 1);
      if (pool_.kind(head) != TermKind::kConstant || pool_.kind(arg) != TermKind::kVariable ||
          pool_.node(arg).sym != v)
        continue;
      for (auto [half, farthest] : g_.farthest_) {
        if (pool_.node(head).sym != half) continue;
        for (auto& [atom, w] : *out)
          if (g_.kb_->Holds(farthest, atom)) w *= kFarthestWeight;
      }
    }
    double total = 0;
    for (const auto& [atom, w] : *out) total += w;
    return total;
  }

  AtomDist Entity(TermId t) {
    switch (pool_.kind(t)) {
      case TermKind::kConstant:
        return {{pool_.node(t).sym, 1.0}};
      case TermKind::kVariable:
        for (auto it = env_.rbegin(); it != env_.rend(); ++it)
          if (it->first == pool_.node(t).sym) return {{it->second, 1.0}};
        Fail("free variable " + pool_.VarName(pool_.node(t).sym));
        return {};
      case TermKind::kApply: {
        TermId head = pool_.child(t, 0);
        if (pool_.kind(head) == TermKind::kConstant && pool_.child_count(t) == 2 &&
            g_.ontology_->ChoiceFor(pool_.type(t)) == pool_.node(head).sym)
          return Select(pool_.child(t, 1));
        Fail("an entity that is not a constant or a choice (a_i, a_l)");
        return {};
      }
      default:
        Fail("an entity of an unexpected form");
        return {};
    }
  }

  // The confidence that a term of type t is true under the current bindings.
  double Truth(TermId t) {
    switch (pool_.kind(t)) {
      case TermKind::kAnd: {
        double p = 1;
        for (uint32_t k = 0; k < pool_.child_count(t) && p > 0; ++k) p *= Truth(pool_.child(t, k));
        return p;
      }
      case TermKind::kApply: {
        TermId head = pool_.child(t, 0);
        if (pool_.kind(head) != TermKind::kConstant) {
          Fail("a predicate variable applied to arguments");
          return 0;
        }
        ConstId pred = pool_.node(head).sym;
        std::vector<AtomDist> args;
        for (uint32_t k = 1; k < pool_.child_count(t); ++k) {
          args.push_back(Entity(pool_.child(t, k)));
          if (args.back().empty()) return 0;
        }
        return Expectation(pred, args);
      }
      default:
        Fail("a truth value that is not a predication");
        return 0;
    }
  }

  // E[pred(args)] over independent argument distributions.
  double Expectation(ConstId pred, const std::vector<AtomDist>& args) {
    std::vector<ConstId> atoms(args.size());
    double total = 0;
    std::vector<size_t> idx(args.size(), 0);
    while (true) {
      double w = 1;
      for (size_t a = 0; a < args.size(); ++a) {
        atoms[a] = args[a][idx[a]].first;
        w *= args[a][idx[a]].second;
      }
      total += w * Atomic(pred, atoms);
      size_t a = 0;
      while (a < args.size() && ++idx[a] == args[a].size()) idx[a++] = 0;
      if (a == args.size()) break;
    }
    return total;
  }

  double Atomic(ConstId pred, const std::vector<ConstId>& atoms) {
    if (g_.kb_->IsMapPredicate(pred)) return g_.kb_->Holds(pred, atoms.data(), static_cast<int>(atoms.size())) ? 1 : 0;
    if (atoms.size() != 1) {
      Fail("predicate '" + g_.ontology_->constant(pred).name + "' over several items");
      return 0;
    }
    const std::string& name = g_.ontology_->constant(atoms[0]).name;
    auto oidx = StartsWith(name, "oidx_") ? ParseInt(name.substr(5)) : std::nullopt;
    if (!oidx) {
      Fail("perceptual predicate '" + g_.ontology_->constant(pred).name + "' applied to '" + name + "'");
      return 0;
    }
    if (!g_.concepts_) return 0.5;
    return std::clamp(g_.concepts_(g_.ontology_->constant(pred).name, *oidx), 0.0, 1.0);
  }

  void Actions(TermId t, std::vector<Grounding>* out) {
    ConstId action = pool_.node(pool_.child(t, 0)).sym;
    std::vector<AtomDist> args;
    for (uint32_t k = 1; k < pool_.child_count(t); ++k) {
      args.push_back(Entity(pool_.child(t, k)));
      if (args.back().empty()) return;
    }
    std::vector<size_t> idx(args.size(), 0);
    while (true) {
      Denotation d{Denotation::Kind::kAction, action, {}, false};
      double w = 1;
      for (size_t a = 0; a < args.size(); ++a) {
        d.args.push_back(args[a][idx[a]].first);
        w *= args[a][idx[a]].second;
      }
      out->push_back({std::move(d), w});
      size_t a = 0;
      while (a < args.size() && ++idx[a] == args[a].size()) idx[a++] = 0;
      if (a == args.size()) break;
    }
  }

  const Grounder& g_;
  semantics::TermPool& pool_;
  semantics::TypeTable& types_;
  const TypeId item_type_, action_type_;
  std::vector<std::pair<VarId, ConstId>> env_;
  std::unordered_map<TermId, AtomDist> select_memo_;
  std::map<TypeId, std::vector<ConstId>> domains_;
  Status error_;
};

Grounder::Grounder(const KnowledgeBase* kb, const semantics::Ontology* ontology, GroundingOptions options,
                   ConceptConfidence concepts)
    : kb_(kb), ontology_(ontology), options_(std::move(options)), concepts_(std::move(concepts)) {
  for (int oidx : options_.items)
    if (auto c = ontology_->Find("oidx_" + std::to_string(oidx))) item_atoms_.push_back(*c);
  for (const char* half : {"north", "south", "east", "west"}) {
    auto h = ontology_->Find(half), f = ontology_->Find(std::string(half) + "ernmost");
    if (h && f) farthest_.push_back({*h, *f});
  }
}

Result<std::vector<Grounding>> Grounder::Ground(semantics::TermPool* pool, TermId term) const {
  if (term == semantics::kNoTerm) return Status::InvalidArgument("cannot ground: no term");
  if (!pool->IsClosed(term)) return Status::InvalidArgument("cannot ground: the term has free variables");
  // The long beta-eta normal form: every predicate argument is an abstraction.
  TermId canonical = pool->Canonical(term);
  GroundingRun run(*this, pool);
  return run.Top(canonical);
}

}  // namespace gda::grounding
