// New words met in a dialog: which unknown word is worth asking about (it is
// a real word whose nearest known words include a concept word, met other than
// only as a verb or adverb unless the word is also an adjective; junk such as
// typos, numbers and function words is never asked about), and the lexical
// entries that make it a synonym of a known concept word or a new concept.
#ifndef GDA_AGENT_DIALOG_NEW_WORDS_H_
#define GDA_AGENT_DIALOG_NEW_WORDS_H_

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "agent/dialog/word_relations.h"
#include "agent/grounding/knowledge_base.h"
#include "agent/parser/lexicon.h"
#include "agent/parser/similarity_index.h"
#include "agent/world/office.h"

namespace gda::dialog {

struct NewWord {
  std::string word;
  std::vector<std::string> neighbours;  // known concept words, most similar first
};

// The first of `unknown` worth a new-word sub-dialog, skipping `seen`,
// `names` (words of people's names such as "ward" or "maroon": they name
// people, they are not properties of things) and `not_properties` (words
// earlier workers said describe no object; may be null). Its neighbours leave out words
// `relations` (may be null) calls contrasting: 'red' is near 'yellow' and
// 'blue' but means neither, so a colour word may come with no neighbour to
// ask about and be learnt as a new concept.
std::optional<NewWord> FindNewWord(const std::vector<std::string>& unknown, const std::set<std::string>& seen,
                                   const parser::Lexicon& lexicon, const parser::SimilarityIndex* similarity,
                                   const grounding::KnowledgeBase& kb, int max_neighbours, double min_similarity,
                                   const std::set<std::string>& names, const WordRelations* relations = nullptr,
                                   const std::set<std::string>* not_properties = nullptr);

// The lower-case words of the people's display names ("robert", "bob", "brown", ...).
std::set<std::string> NameWords(const world::Office& office);

// True when some entry of `word` means a perceptual predicate (over items).
bool IsConceptWord(const std::string& word, const parser::Lexicon& lexicon, const grounding::KnowledgeBase& kb);

// Entry lines giving `word` every concept entry of `neighbour` ("golden :- N : yellow").
std::vector<std::string> SynonymEntryLines(const std::string& word, const std::string& neighbour,
                                           const parser::Lexicon& lexicon, const grounding::KnowledgeBase& kb);

// Entry lines for a new concept predicate `word`, as a bare noun and as an
// adjective; with `concept`, lines for `word` meaning that predicate instead.
std::vector<std::string> NewConceptEntryLines(const std::string& word, const std::string& concept = "");

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_NEW_WORDS_H_
