#include "agent/grounding/denotation.h"

namespace gda::grounding {

std::string Denotation::ToString(const semantics::Ontology& ontology) const {
  if (kind == Kind::kTruth) return truth ? "true" : "false";
  std::string out = ontology.constant(head).name;
  if (kind == Kind::kAtom) return out;
  out += "(";
  for (size_t i = 0; i < args.size(); ++i) out += (i ? ", " : "") + ontology.constant(args[i]).name;
  return out + ")";
}

}  // namespace gda::grounding
