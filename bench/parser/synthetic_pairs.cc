#include "synthetic_pairs.h"

#include <random>

#include "agent/parser/tokenizer.h"

namespace gda::bench {

namespace {

struct Word {
  const char* surface;
  const char* constant;
};

const Word kPeople[] = {{"peggy", "p"},  {"richard", "r"}, {"david", "d"}, {"robert", "b"}, {"nancy", "n"},
                        {"heidi", "h"},  {"mallory", "m"}, {"sybil", "s"}, {"walter", "w"}, {"bob", "b"},
                        {"dave", "d"},   {"walt", "w"},    {"peg", "p"},   {"rich", "r"},   {"mal", "m"}};
const Word kNouns[] = {{"can", "can"},         {"cylinder", "cylinder"}, {"container", "container"},
                       {"tower", "tower"},     {"block", "block"},       {"column", "column"},
                       {"rectangle", "rectangle"}, {"pringles", "pringles"}, {"tube", "cylinder"},
                       {"tin", "can"},         {"box", "block"},         {"jar", "container"}};
const Word kAdjs[] = {{"yellow", "yellow"}, {"blue", "blue"},   {"white", "white"},   {"empty", "empty"},
                      {"metallic", "metallic"}, {"long", "long"}, {"clear", "clear"}, {"styrofoam", "styrofoam"},
                      {"golden", "yellow"}, {"shiny", "metallic"}, {"azure", "blue"}, {"transparent", "clear"}};
const Word kRooms[] = {{"kitchen", "kitchen"}, {"lab", "lab"}, {"lounge", "lounge"}, {"pod", "pod"},
                       {"conference room", "conference"}, {"printer room", "printer"}, {"office", "office"},
                       {"laboratory", "lab"}, {"breakroom", "lounge"}};
const char* kBring[] = {"bring", "give", "deliver", "fetch", "hand", "carry"};
const char* kGo[] = {"go", "walk", "head", "proceed", "travel"};
const char* kMove[] = {"move", "take", "relocate", "transfer"};
const char* kFillers[] = {"please", "robot", "now", "quickly", "thanks"};

template <typename T, size_t N>
const T& Pick(const T (&a)[N], std::mt19937_64& rng) {
  return a[std::uniform_int_distribution<size_t>(0, N - 1)(rng)];
}

std::string ItemForm(const std::vector<Word>& adjs, const Word& noun) {
  std::string body;
  std::vector<std::string> conj;
  for (const Word& a : adjs) conj.push_back(std::string(a.constant) + "(x)");
  conj.push_back(std::string(noun.constant) + "(x)");
  body = conj.back();
  for (size_t i = conj.size() - 1; i-- > 0;) body = "and(" + conj[i] + ", " + body + ")";
  return "a_i(lambda x:i.(" + body + "))";
}

std::string Describe(const std::vector<Word>& adjs, const Word& noun) {
  std::string s;
  for (const Word& a : adjs) s += std::string(a.surface) + " ";
  return s + noun.surface;
}

}  // namespace

std::vector<parser::TrainingPair> SyntheticPairs(size_t count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<parser::TrainingPair> out;
  while (out.size() < count) {
    int kind = std::uniform_int_distribution<int>(0, 4)(rng);
    std::vector<Word> adjs;
    int n_adj = std::uniform_int_distribution<int>(0, 2)(rng);
    for (int i = 0; i < n_adj; ++i) {
      Word a = Pick(kAdjs, rng);
      bool dup = false;
      for (const Word& b : adjs) dup |= std::string(b.constant) == a.constant;
      if (!dup) adjs.push_back(a);
    }
    Word noun = Pick(kNouns, rng);
    Word person = Pick(kPeople, rng);
    Word room = Pick(kRooms, rng);
    Word room2 = Pick(kRooms, rng);
    parser::TrainingPair p;
    switch (kind) {
      case 0:
        p.utterance = std::string(Pick(kBring, rng)) + " the " + Describe(adjs, noun) + " to " + person.surface;
        p.form = "bring(" + ItemForm(adjs, noun) + ", " + person.constant + ")";
        break;
      case 1:
        p.utterance = std::string(Pick(kBring, rng)) + " " + person.surface + " the " + Describe(adjs, noun);
        p.form = "bring(" + ItemForm(adjs, noun) + ", " + person.constant + ")";
        break;
      case 2:
        p.utterance = std::string(Pick(kGo, rng)) + " to the " + room.surface;
        p.form = std::string("walk(a_l(lambda x:l.(") + room.constant + "(x))))";
        break;
      case 3:
        p.utterance = std::string(Pick(kGo, rng)) + " to " + person.surface + " 's office";
        p.form = std::string("walk(a_l(lambda x:l.(and(office(x), possesses(") + person.constant + ", x)))))";
        break;
      default:
        if (std::string(room.constant) == room2.constant) continue;
        p.utterance = std::string(Pick(kMove, rng)) + " the " + Describe(adjs, noun) + " from the " + room.surface +
                      " to the " + room2.surface;
        p.form = "move(" + ItemForm(adjs, noun) + ", a_l(lambda y:l.(" + room.constant + "(y))), a_l(lambda z:l.(" +
                 room2.constant + "(z))))";
        break;
    }
    out.push_back(p);
  }
  return out;
}

std::vector<std::string> SyntheticCommands(size_t count, int tokens, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::string> out;
  std::vector<parser::TrainingPair> pairs = SyntheticPairs(count * 4, seed + 1);
  for (const parser::TrainingPair& p : pairs) {
    if (out.size() >= count) break;
    std::string u = p.utterance;
    int n = static_cast<int>(parser::Tokenize(u).size());
    if (n > tokens) continue;
    while (n < tokens) {
      u = (std::uniform_int_distribution<int>(0, 1)(rng) ? std::string(Pick(kFillers, rng)) + " " + u
                                                          : u + " " + Pick(kFillers, rng));
      ++n;
    }
    out.push_back(u);
  }
  return out;
}

}  // namespace gda::bench
