// A Denotation is what a logical form refers to in the world: an atom (a room,
// a person, an object, yes/no), a truth value, or an action with its arguments
// (walk(3414), bring(oidx_6, b), move(oidx_11, 3510, 3416)). A Grounding pairs
// one with a confidence. Plain values.
#ifndef GDA_AGENT_GROUNDING_DENOTATION_H_
#define GDA_AGENT_GROUNDING_DENOTATION_H_

#include <string>
#include <vector>

#include "agent/semantics/ontology.h"

namespace gda::grounding {

struct Denotation {
  enum class Kind { kAtom, kTruth, kAction };
  Kind kind = Kind::kAtom;
  semantics::ConstId head = -1;         // the atom, or the action constant
  std::vector<semantics::ConstId> args;  // action arguments in ontology order
  bool truth = false;

  bool operator==(const Denotation& o) const {
    return kind == o.kind && head == o.head && args == o.args && truth == o.truth;
  }
  // "3414", "true", "walk(3414)", "bring(oidx_6, b)".
  std::string ToString(const semantics::Ontology& ontology) const;
};

struct Grounding {
  Denotation denotation;
  double confidence = 0;  // the groundings of one form sum to 1
};

}  // namespace gda::grounding

#endif  // GDA_AGENT_GROUNDING_DENOTATION_H_
