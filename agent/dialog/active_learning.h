// Opportunistic active learning: which concept word to ask about among the
// nearby objects, and how. On-topic words (in the command) come first, then
// off-topic ones sampled in proportion to how unsure the models are about the
// objects tasks involve. A word none of the nearby objects is known to fit is
// asked as "show me one"; otherwise the agent asks yes/no about the nearby
// object it is least sure of. A question already asked is never asked again.
#ifndef GDA_AGENT_DIALOG_ACTIVE_LEARNING_H_
#define GDA_AGENT_DIALOG_ACTIVE_LEARNING_H_

#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "agent/dialog/question.h"
#include "agent/perception/concept_store.h"

namespace gda::dialog {

struct ConceptQuestionContext {
  const perception::ConceptStore* concepts = nullptr;
  std::vector<int> nearby;  // objects shown to the worker
  std::vector<int> items;   // objects tasks may involve (uncertainty is measured on these)
  std::vector<std::string> on_topic;  // concept words of the command, in order
  bool off_topic = true;
  const std::set<std::string>* asked = nullptr;  // question keys asked so far
};

// The next concept question, or nullopt when there is nothing worth asking.
std::optional<Question> NextConceptQuestion(const ConceptQuestionContext& ctx, std::mt19937_64* rng);

// How unsure the models are about `word` over `items`: 1 - mean max(c, 1 - c), in [0, 0.5].
double Uncertainty(const perception::ConceptStore& concepts, const std::string& word, const std::vector<int>& items);
// The same for a model at hand.
double Uncertainty(const perception::ConceptModel& model, const std::vector<int>& items);

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_ACTIVE_LEARNING_H_
