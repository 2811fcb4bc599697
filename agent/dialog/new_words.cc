#include "agent/dialog/new_words.h"

#include <algorithm>
#include <cctype>

namespace gda::dialog {
namespace {

// Words that carry no property of objects; never asked about even when unknown.
const std::set<std::string> kFunctionWords = {
    "a",    "an",   "the",  "to",    "from", "of",   "in",    "on",   "at",   "by",    "for",  "with", "and",
    "or",   "it",   "its",  "this",  "that", "these", "those", "please", "can", "could", "would", "will", "you",
    "me",   "my",   "i",    "is",    "are",  "be",   "there", "here", "then", "now",   "thank", "thanks", "just",
    "some", "one",  "up",   "down",  "over", "into", "onto",  "out",  "off",  "him",   "her",  "his",  "them",
    "room", "go",   "get",  "robot", "also", "so",   "very",  "which", "what", "where", "who", "has",
    "somewhere", "something", "someone", "somebody", "anywhere", "anything", "anyone", "everything", "nothing",
    "place", "thing", "object", "item", "stuff", "take", "bring", "give", "put", "need", "needs", "want", "like",
    // Places and directions in a building, and counting: not properties of things on a table.
    "person", "people", "hall", "hallway", "corridor", "floor", "building", "way", "side", "corner", "end", "door",
    "across", "opposite", "straight", "next", "near", "far", "first", "second", "third", "last", "two", "three",
    "four", "five", "good", "great", "nice", "okay", "works", "marked", "area", "spot", "location"};

constexpr int kNeighboursLookedAt = 3;

bool LooksLikeAWord(const std::string& w) {
  return w.size() >= 3 && std::all_of(w.begin(), w.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)); });
}

}  // namespace

bool IsConceptWord(const std::string& word, const parser::Lexicon& lexicon, const grounding::KnowledgeBase& kb) {
  const std::vector<size_t>* entries = lexicon.EntriesStartingWith(word);
  if (!entries) return false;
  const semantics::Ontology& ontology = lexicon.ontology();
  for (size_t i : *entries) {
    const parser::LexicalEntry& e = lexicon.entry(i);
    if (e.tokens.size() != 1) continue;
    std::vector<semantics::ConstId> constants;
    lexicon.pool().CollectConstants(e.term, &constants);
    for (semantics::ConstId c : constants)
      if (ontology.types().ToString(ontology.constant(c).type) == "<i,t>" && !kb.IsMapPredicate(c)) return true;
  }
  return false;
}

std::optional<NewWord> FindNewWord(const std::vector<std::string>& unknown, const std::set<std::string>& seen,
                                   const parser::Lexicon& lexicon, const parser::SimilarityIndex* similarity,
                                   const grounding::KnowledgeBase& kb, int max_neighbours, double min_similarity,
                                   const std::set<std::string>& names, const WordRelations* relations,
                                   const std::set<std::string>* not_properties) {
  if (!similarity) return std::nullopt;
  for (const std::string& w : unknown) {
    const bool plural_of_function_word = w.back() == 's' && kFunctionWords.count(w.substr(0, w.size() - 1));
    if (seen.count(w) || kFunctionWords.count(w) || plural_of_function_word || !LooksLikeAWord(w) ||
        !similarity->HasVector(w) || names.count(w) || (not_properties && not_properties->count(w)))
      continue;
    // A word WordNet knows only as a verb or an adverb ("directly", "identify"),
    // or that its tagged corpus saw only as one ("find": 13 uses as a verb,
    // none of its two noun senses; the vectors keep a row per part of speech
    // that was seen), is no property of things: "Can 'find' describe an
    // object?" was a question of its own after "find dr sybil smalt".
    if (relations && !relations->MayDescribeAThing(w)) continue;
    const bool seen_as_verb_or_adverb = similarity->HasVector(w + "|verb") || similarity->HasVector(w + "|adv");
    if (seen_as_verb_or_adverb && !similarity->HasVector(w + "|noun") && !similarity->HasVector(w + "|adj")) continue;
    // Ask only when the word's nearest known words are concept words: "grab" is
    // nearest to "take", so it is a verb to borrow, not a property to ask about.
    NewWord nw{w, {}};
    bool near_a_concept = false;
    // A word with no adjective sense that met a concept word only as a verb or
    // an adverb ("find" and "can", "pass" and "clear") is no property of
    // things; "wet" and "clean", adjectives too, still count such a meeting.
    const bool has_adjective_sense = similarity->HasVector(w + "|adj");
    for (const parser::Neighbour& n : similarity->Nearest(w, kNeighboursLookedAt)) {
      if (n.similarity < min_similarity) break;
      if (!has_adjective_sense && (n.sense == "verb" || n.sense == "adv")) continue;
      if (!IsConceptWord(n.word, lexicon, kb)) continue;
      near_a_concept = true;
      if (relations && relations->Contrasting(w, n.word)) continue;  // a sibling or an antonym
      if (static_cast<int>(nw.neighbours.size()) < max_neighbours) nw.neighbours.push_back(n.word);
    }
    if (near_a_concept) return nw;
  }
  return std::nullopt;
}

std::vector<std::string> SynonymEntryLines(const std::string& word, const std::string& neighbour,
                                           const parser::Lexicon& lexicon, const grounding::KnowledgeBase& kb) {
  std::vector<std::string> lines;
  const std::vector<size_t>* entries = lexicon.EntriesStartingWith(neighbour);
  if (!entries) return lines;
  for (size_t i : *entries) {
    const parser::LexicalEntry& e = lexicon.entry(i);
    if (e.tokens.size() != 1) continue;
    std::string line = lexicon.EntryLine(i);
    size_t sep = line.find(" :- ");
    if (sep == std::string::npos) continue;
    // Only the concept senses: the neighbour's other senses are not what the worker confirmed.
    std::vector<semantics::ConstId> constants;
    lexicon.pool().CollectConstants(e.term, &constants);
    bool concept = false;
    for (semantics::ConstId c : constants)
      concept = concept || (lexicon.ontology().types().ToString(lexicon.ontology().constant(c).type) == "<i,t>" &&
                            !kb.IsMapPredicate(c));
    if (concept) lines.push_back(word + line.substr(sep));
  }
  return lines;
}

std::set<std::string> NameWords(const world::Office& office) {
  std::set<std::string> words;
  for (const world::Person& p : office.people()) {
    std::string w;
    for (char c : p.display_name + " ") {
      if (std::isalpha(static_cast<unsigned char>(c))) {
        w += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      } else {
        if (!w.empty()) words.insert(w);
        w.clear();
      }
    }
  }
  return words;
}

std::vector<std::string> NewConceptEntryLines(const std::string& word, const std::string& concept) {
  const std::string& c = concept.empty() ? word : concept;
  return {word + " :- N : " + c, word + " :- N/N : lambda P:<i,t>.(and(" + c + ", P))"};
}

}  // namespace gda::dialog
