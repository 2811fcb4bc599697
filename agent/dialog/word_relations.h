// WordRelations answers, from WordNet's database files (Debian wordnet-base,
// the files scripts/build-word-vectors.sh builds the word vectors from),
// whether two words that word vectors put close together contrast rather than
// mean the same: siblings under one hypernym ("red" and "yellow" are both
// chromatic colours), satellites of one adjective head, antonyms ("heavy",
// "light"). New-word questions use it so that they never ask whether 'red'
// means 'yellow'. Reads the files on each query (binary search in the sorted
// index, a seek into the data file) the first time a pair is asked, and
// remembers the answer: a dialog asks the same few pairs again and again, and
// the file reads were a tenth of a served turn's CPU with real workers'
// commands. Safe from any thread.
#ifndef GDA_AGENT_DIALOG_WORD_RELATIONS_H_
#define GDA_AGENT_DIALOG_WORD_RELATIONS_H_

#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "agent/util/status.h"

namespace gda::dialog {

class WordRelations {
 public:
  static constexpr const char* kDefaultDir = "/usr/share/wordnet";
  static constexpr int kSensesPerPart = 2;      // a word's first senses per part of speech that are compared
  static constexpr int kSensesForSynonyms = 8;  // ... that are looked at for a shared synset

  // NotFound when `wordnet_dir` lacks index.noun, index.adj, data.noun or data.adj.
  static Result<std::unique_ptr<WordRelations>> Open(const std::string& wordnet_dir);

  // True when `a` and `b` are siblings, antonyms or values of one attribute in
  // their first senses and share no synset in any sense (words of one synset are
  // synonyms, never contrasting; nor is a satellite adjective and its head).
  // Words WordNet does not know contrast with nothing.
  bool Contrasting(const std::string& a, const std::string& b) const;

  // True when WordNet has `word` as a noun or an adjective, or lacks it (a
  // brand, a misspelling: it may name a thing). False for a word WordNet knows
  // only as a verb or an adverb ("directly", "identify"), which names no
  // property of things.
  bool MayDescribeAThing(const std::string& word) const;

  // The relations at kDefaultDir, opened on first use and shared by every
  // dialog; null (and one warning logged) when WordNet is not installed.
  static const WordRelations* Default();

 private:
  static constexpr size_t kMaxRemembered = size_t{1} << 16;  // pairs; forgotten all at once past this

  explicit WordRelations(std::string dir) : dir_(std::move(dir)) {}
  bool ContrastingIn(const std::string& a, const std::string& b) const;
  // The answer remembered under `key`, else compute() remembered (the files are read outside the lock).
  template <typename Compute>
  bool Remembered(const std::string& key, Compute compute) const;
  std::string dir_;
  mutable std::mutex mu_;
  // "a\tb" -> Contrasting(a, b); "\nw" -> MayDescribeAThing(w) (tokens hold neither character)
  mutable std::unordered_map<std::string, bool> answers_;
};

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_WORD_RELATIONS_H_
