#include "agent/grounding/knowledge_base.h"

#include <set>
#include <string>

namespace gda::grounding {

using semantics::TypeId;

uint64_t KnowledgeBase::Key(ConstId pred, const ConstId* args, int n) {
  // Constants are far fewer than 2^16, and map predicates take at most two arguments.
  uint64_t key = static_cast<uint64_t>(pred) + 1;
  for (int i = 0; i < n; ++i) key = (key << 16) | (static_cast<uint64_t>(args[i]) + 1);
  return key;
}

Result<KnowledgeBase> KnowledgeBase::Build(const world::Office& office, const semantics::Ontology& ontology) {
  KnowledgeBase kb;
  kb.ontology_ = &ontology;
  const std::string path = office.dir() + "/static_facts.txt";
  for (const world::Fact& fact : office.facts()) {
    auto pred = ontology.Find(fact.predicate);
    // Predicates the world gained after snapshots were first saved: an older
    // snapshot's ontology lacks them and has no use for their facts. Any other
    // missing predicate is a broken ontology and named.
    static const std::set<std::string> kAddedSince = {"location",     "corner",       "easternmost", "westernmost",
                                                      "northernmost", "southernmost", "largest",     "smallest",
                                                      "tallest"};
    if (!pred && kAddedSince.count(fact.predicate)) continue;
    if (!pred) return Status::AtLine(path, fact.line, "predicate '" + fact.predicate + "' is not in the ontology");
    const semantics::TypeTable& types = ontology.types();
    TypeId t = ontology.constant(*pred).type;
    if (types.Arity(t) != static_cast<int>(fact.args.size()))
      return Status::AtLine(path, fact.line, "'" + fact.predicate + "' has type " + types.ToString(t) + " in the ontology");
    std::vector<ConstId> args;
    for (const std::string& a : fact.args) {
      auto c = ontology.Find(a);
      if (!c) return Status::AtLine(path, fact.line, "'" + a + "' is not in the ontology");
      if (ontology.constant(*c).type != types.Arg(t))
        return Status::AtLine(path, fact.line, "'" + a + "' has the wrong type for '" + fact.predicate + "'");
      args.push_back(*c);
      t = types.Ret(t);
    }
    if (args.size() > 3) return Status::AtLine(path, fact.line, "map facts take at most three arguments");
    kb.facts_.insert(Key(*pred, args.data(), static_cast<int>(args.size())));
    if (ontology.constant(*pred).commutative && args.size() == 2) {
      ConstId swapped[2] = {args[1], args[0]};
      kb.facts_.insert(Key(*pred, swapped, 2));
    }
  }
  return kb;
}

bool KnowledgeBase::Holds(ConstId pred, const ConstId* args, int n) const { return facts_.count(Key(pred, args, n)) > 0; }

bool KnowledgeBase::IsMapPredicate(ConstId pred) const {
  const semantics::TypeTable& types = ontology_->types();
  TypeId t = ontology_->constant(pred).type;
  if (!types.IsFunction(t) || !types.EndsInTruth(t)) return false;
  // Every argument is a room or a person: perception grounds predicates over items.
  for (; types.IsFunction(t); t = types.Ret(t)) {
    TypeId arg = types.Arg(t);
    if (types.IsFunction(arg)) return false;
    const std::string name = types.ToString(arg);
    if (name != "l" && name != "p") return false;
  }
  return true;
}

}  // namespace gda::grounding
