// Word kinds from conversations: the agent asks about an unknown word whether
// it can describe an object ("Can 'map' describe an object, the way 'can',
// 'yellow' or 'heavy' do?"). Words the workers of earlier phases said describe
// none are not asked about again (AgentConfig::not_property_words): every
// such question is one more turn before the task, in walks as in deliveries.
#ifndef GDA_AGENT_LEARNING_WORD_KINDS_H_
#define GDA_AGENT_LEARNING_WORD_KINDS_H_

#include <string>
#include <vector>

#include "agent/learning/conversation.h"
#include "agent/parser/lexicon.h"
#include "agent/perception/concept_store.h"

namespace gda::learning {

// Words at least `min_workers` distinct workers said describe no object, more
// workers than said they do; sorted. Words the lexicon or the concept store
// know are left out (they are not asked about anyway, and "bottle" is a
// concept whatever one worker answered).
std::vector<std::string> NotPropertyWords(const Conversations& conversations, const parser::Lexicon& lexicon,
                                          const perception::ConceptStore& concepts, int min_workers = 2);

}  // namespace gda::learning

#endif  // GDA_AGENT_LEARNING_WORD_KINDS_H_
