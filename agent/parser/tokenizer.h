// Splits a worker's utterance into the tokens the lexicon is written in:
// lowercase, "bob's" -> "bob" "'s", punctuation dropped, hyphens split, room
// names such as "3414a" and numbers kept whole. Bytes outside ASCII stay inside
// their word (so such words are simply unknown); control characters separate.
#ifndef GDA_AGENT_PARSER_TOKENIZER_H_
#define GDA_AGENT_PARSER_TOKENIZER_H_

#include <string>
#include <string_view>
#include <vector>

namespace gda::parser {

std::vector<std::string> Tokenize(std::string_view utterance);

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_TOKENIZER_H_
