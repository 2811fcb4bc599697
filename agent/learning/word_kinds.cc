#include "agent/learning/word_kinds.h"

#include <map>
#include <set>

namespace gda::learning {

std::vector<std::string> NotPropertyWords(const Conversations& conversations, const parser::Lexicon& lexicon,
                                          const perception::ConceptStore& concepts, int min_workers) {
  std::map<std::string, std::set<std::string>> yes, no;  // word -> workers
  for (const FinishedDialog& d : conversations.dialogs)
    for (const auto& [word, property] : d.word_kinds) (property ? yes : no)[word].insert(d.worker);
  std::vector<std::string> out;
  for (const auto& [word, workers] : no) {
    const size_t said_yes = yes.count(word) ? yes.at(word).size() : 0;
    if (static_cast<int>(workers.size()) < min_workers || workers.size() <= said_yes) continue;
    if (lexicon.HasWord(word) || concepts.Has(word)) continue;
    out.push_back(word);
  }
  return out;  // std::map order: sorted
}

}  // namespace gda::learning
