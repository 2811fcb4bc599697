// The names a deployment's world gives its people and rooms, as lexicon lines
// (`surface :- Category : semantics`) the Initial agent adds to the seed
// lexicon: workers say "dave", "daves office", "mal", "B" (the letter on the
// person's picture). (Room numbers after "office" need no entry: the parser
// never skips a number; see feature::kSkipNumber.) The paper's seed lexicon knows only some
// first names; these entries come from people.csv and static_facts.txt, so a
// new office needs no lexicon edits.
#ifndef GDA_AGENT_WORLD_WORLD_LEXICON_H_
#define GDA_AGENT_WORLD_WORLD_LEXICON_H_

#include <string>
#include <vector>

#include "agent/world/office.h"

namespace gda::world {

// Every name of a person: first, nickname, last, "first last", "nick last",
// "dr last" for a doctor, and the picture's letter; lower case.
std::vector<std::string> PersonNames(const Person& person);

// Lexicon lines, one entry each, with '#' comments saying where they come from.
std::string WorldLexiconText(const Office& office);

// The lines of WorldLexiconText that read an owner's name as their office
// ("dave :- NP : a_l(lambda y:l.(possesses(d, y)))"): metonymies, which the
// Initial agent doubts where the person reads as well.
std::vector<std::string> OfficeForNameLines(const Office& office);

}  // namespace gda::world

#endif  // GDA_AGENT_WORLD_WORLD_LEXICON_H_
