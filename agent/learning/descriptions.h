// Concept evidence from tasks that were done. A worker who typed "bring the
// blue pringles can to bob" and saw oidx_13 delivered has said that blue,
// pringles and can apply to oidx_13 — about exactly the objects the agent must
// find, which concept questions (about objects nearby) never show it. The
// words are read through the agent's parser: the perceptual predicates of the
// command's best grounded reading (rooms and people are not perceptual, so
// "from the lab" adds nothing), and of answers to "What should I deliver?".
// They become descriptions in the concept store (ConceptModel::SetDescriptions):
// counted once per worker, with the number of workers who described each
// object at all (a word nobody used for a much-described object is evidence
// too), moving confidence, never training a classifier.
#ifndef GDA_AGENT_LEARNING_DESCRIPTIONS_H_
#define GDA_AGENT_LEARNING_DESCRIPTIONS_H_

#include <map>
#include <string>
#include <vector>

#include "agent/learning/pair_induction.h"
#include "agent/parser/lexicon.h"
#include "agent/parser/similarity_index.h"
#include "agent/parser/weights.h"
#include "agent/perception/concept_store.h"
#include "agent/world/office.h"

namespace gda::learning {

struct DescriptionStats {
  int utterances = 0;  // commands and patient answers of successful dialogs read
  int described = 0;   // of those, with a perceptual word for the patient
  int pairs = 0;       // distinct (predicate, object) described
};

// The object a pair's utterance describes: the patient of a bring / move
// command or a patient answer ("oidx_13"); -1 when there is none.
int DescribedObject(const GroundedPair& pair);

struct Descriptions {
  std::map<std::string, std::map<int, int>> words;  // predicate -> oidx -> distinct workers who used it
  std::map<int, int> describers;                    // oidx -> distinct workers who used any of `words`' predicates
};

// The descriptions in `pairs` (InducePairs of successful dialogs), parsed with
// the given parser; `items` are the objects groundings may pick. Predicates
// are canonical (a synonym counts for its own).
Descriptions CollectDescriptions(const parser::Lexicon& lexicon, const parser::Weights& weights,
                                 const parser::SimilarityIndex* similarity, const world::Office& office,
                                 const std::vector<int>& items, const perception::ConceptStore& concepts,
                                 const std::vector<GroundedPair>& pairs, DescriptionStats* stats);

// `concepts`' descriptions and describers become its own plus `added`'s.
Status AddDescriptions(const Descriptions& added, perception::ConceptStore* concepts);

}  // namespace gda::learning

#endif  // GDA_AGENT_LEARNING_DESCRIPTIONS_H_
