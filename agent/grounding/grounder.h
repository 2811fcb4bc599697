// The Grounder turns a logical form into what it refers to in the office, with
// confidences: map predicates are true or false by the KnowledgeBase,
// perceptual predicates (over items) ask the concept models, `and` multiplies
// confidences, a_i/a_l select among the atoms of their type in proportion to
// how well each fits, and abstractions range over every atom of their type
// (items over the objects a task may involve). A choice among several rooms
// that a half of the map narrows ("the lab on the right": east holds of three
// labs) prefers the one farthest that way (easternmost), as a listener reads a
// relative "right": the map predicates' own superlatives, where the world has
// them (data/office/static_facts.txt). The Grounder borrows the
// knowledge base and the concept source; it is safe to share between threads
// when the concept source is.
#ifndef GDA_AGENT_GROUNDING_GROUNDER_H_
#define GDA_AGENT_GROUNDING_GROUNDER_H_

#include <functional>
#include <string>
#include <vector>

#include "agent/grounding/denotation.h"
#include "agent/grounding/knowledge_base.h"
#include "agent/semantics/term_pool.h"
#include "agent/util/status.h"

namespace gda::grounding {

// Confidence in [0, 1] that perceptual predicate `predicate` applies to object
// `oidx`; 0.5 means the agent does not know.
using ConceptConfidence = std::function<double(const std::string& predicate, int oidx)>;

struct GroundingOptions {
  // The objects that items range over: by default the eight test objects that tasks ask for.
  std::vector<int> items = {6, 11, 12, 13, 22, 25, 26, 28};
  // Groundings below this confidence (before normalisation) are dropped.
  double min_confidence = 1e-9;
};

class Grounder {
 public:
  // `concepts` may be empty: every perceptual predicate is then 0.5 (untrained).
  Grounder(const KnowledgeBase* kb, const semantics::Ontology* ontology, GroundingOptions options,
           ConceptConfidence concepts = {});

  // The denotations of `term` (a closed term in `pool`), best first, with
  // confidences that sum to 1. An empty list means nothing in the world fits
  // (e.g. "the kitchen by bob 's office"). A term of a kind the world cannot
  // answer (a free variable, an unapplied higher-order predicate) is an error.
  Result<std::vector<Grounding>> Ground(semantics::TermPool* pool, semantics::TermId term) const;

  const GroundingOptions& options() const { return options_; }
  void set_concepts(ConceptConfidence concepts) { concepts_ = std::move(concepts); }

 private:
  friend class GroundingRun;
  const KnowledgeBase* kb_;
  const semantics::Ontology* ontology_;
  GroundingOptions options_;
  ConceptConfidence concepts_;
  std::vector<semantics::ConstId> item_atoms_;  // the constants oidx_N of options_.items
  // (north, northernmost), (east, easternmost), ...: the halves whose superlative the ontology has.
  std::vector<std::pair<semantics::ConstId, semantics::ConstId>> farthest_;
};

}  // namespace gda::grounding

#endif  // GDA_AGENT_GROUNDING_GROUNDER_H_
