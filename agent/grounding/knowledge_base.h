// The KnowledgeBase holds the office's map facts over ontology constants:
// room types, owners, adjacency and directions. Closed world: a fact not
// listed is false. Commutative predicates ('*' in the ontology) hold in both
// argument orders. Immutable after Build; safe to share between threads.
#ifndef GDA_AGENT_GROUNDING_KNOWLEDGE_BASE_H_
#define GDA_AGENT_GROUNDING_KNOWLEDGE_BASE_H_

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "agent/semantics/ontology.h"
#include "agent/util/status.h"
#include "agent/world/office.h"

namespace gda::grounding {

using semantics::ConstId;

class KnowledgeBase {
 public:
  // Maps every fact of `office` onto `ontology` constants; a fact naming a
  // predicate or atom the ontology lacks is an error naming the file and line.
  static Result<KnowledgeBase> Build(const world::Office& office, const semantics::Ontology& ontology);

  // True when the fact pred(args...) is in the map (closed world).
  bool Holds(ConstId pred, const ConstId* args, int n) const;
  bool Holds(ConstId pred, ConstId a) const { return Holds(pred, &a, 1); }
  bool Holds(ConstId pred, ConstId a, ConstId b) const {
    ConstId args[2] = {a, b};
    return Holds(pred, args, 2);
  }
  // True for predicates over rooms and people, grounded by the map rather than
  // by perception, whether or not any fact uses them.
  bool IsMapPredicate(ConstId pred) const;
  size_t size() const { return facts_.size(); }

 private:
  static uint64_t Key(ConstId pred, const ConstId* args, int n);

  const semantics::Ontology* ontology_ = nullptr;
  std::unordered_set<uint64_t> facts_;
};

}  // namespace gda::grounding

#endif  // GDA_AGENT_GROUNDING_KNOWLEDGE_BASE_H_
