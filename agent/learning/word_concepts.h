// Induced words that name things become concepts of their own. Lexicon
// induction explains an unknown word of a done delivery ("take the aspirin to
// walter", oidx_6 delivered) by whichever known property holds of the object,
// and so learns aspirin :- N : bean, potato :- N : thin, medicine :- NP :
// a_i(plastic): the word then grounds through a classifier of another word,
// and every description with it counts for that word (descriptions.h). Such a
// word becomes a perceptual predicate named after itself, with the entries a
// concept word gets (dialog::NewConceptEntryLines); the workers' descriptions
// of the objects they called so give it its meaning, as they do for words the
// agent asked about. Spelling variants (grey :- gray) keep what induction found.
#ifndef GDA_AGENT_LEARNING_WORD_CONCEPTS_H_
#define GDA_AGENT_LEARNING_WORD_CONCEPTS_H_

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "agent/learning/pair_induction.h"
#include "agent/parser/parser_model.h"
#include "agent/perception/concept_store.h"
#include "agent/util/status.h"

namespace gda::learning {

// True for two spellings of one word: a plural (can / cans, box / boxes), or
// one letter changed, added or dropped in words of 4 letters or more (grey /
// gray, printetr / printer). "can" / "cap" are two words.
bool SpellingVariants(const std::string& a, const std::string& b);

struct WordConcept {
  std::string word;     // "aspirin"
  std::string induced;  // the properties induction explained it by: "bean", "object,plastic"
  std::string concept;  // what it means now: itself, or the concept it spells ("chip" -> "chips")
  // DescribedNewWords: the object most of its uses described, the workers who
  // used it so and every worker's use of it for any object.
  int object = -1, workers = 0, uses = 0;
};

// The one-word induced entries of `model` for words the `base` lexicon lacks
// whose meanings name properties of items and nothing else but conjunctions
// and the item choice a_i (medicine :- N : object and NP : a_i(plastic)).
// `may_name` filters the words (names of people, closed-class words). A
// spelling variant of an induced property keeps it (grey :- gray: not
// listed), a spelling variant of another concept means that concept (chip :-
// hollow becomes chips), any other word is its own concept. Sorted by word.
std::vector<WordConcept> InducedPropertyWords(const parser::Lexicon& base, const parser::ParserModel& model,
                                              const perception::ConceptStore& concepts,
                                              const std::function<bool(const std::string&)>& may_name);

// Words no entry of `lexicon` has that workers used for one object more often
// than chance allows: on the ICRA folds "wipes" for the wet ones container (3
// of the 3 workers who used it), "pills" for the zinc pill jar (5 of 5). Read are the
// utterances of `pairs` that describe an object (DescribedObject: patient
// answers, delivery and relocation commands of done tasks), up to the first
// locative preposition ("the can on the table", "the wipes to bob"); a word
// counts once per worker and object. A word is taken when at least 2 workers
// used it for its object and the chance of that many of its uses falling on
// that object, were each use on an object in proportion to how many workers
// described it, is at most `max_p` (a word for the only object described
// carries no such evidence). `may_name` filters the words; a spelling
// of a concept means it ("botle": "bottle"), a spelling of another word of the
// lexicon is left out (the parser reads it so); of two new spellings ("pill",
// "pills") the one more workers used is the concept. Sorted by word.
std::vector<WordConcept> DescribedNewWords(const std::vector<GroundedPair>& pairs, const parser::Lexicon& lexicon,
                                           const perception::ConceptStore& concepts,
                                           const std::function<bool(const std::string&)>& may_name,
                                           double max_p = 0.01);

// `model` with each of `words` (InducedPropertyWords) read as its concept: the
// word's induced entries replaced by NewConceptEntryLines of the concept
// (aspirin :- N : aspirin; chip :- N : chips); a word that is its own concept
// becomes an ontology constant of type <i,t> and a predicate of `concepts`
// (untrained until votes or descriptions come). Words the ontology holds with
// another type are left as they were and dropped from *words.
Result<parser::ParserModel> WithWordConcepts(const parser::ParserModel& model, std::vector<WordConcept>* words,
                                             perception::ConceptStore* concepts);

}  // namespace gda::learning

#endif  // GDA_AGENT_LEARNING_WORD_CONCEPTS_H_
