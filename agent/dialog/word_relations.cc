#include "agent/dialog/word_relations.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

namespace gda::dialog {
namespace {

// One synset line of data.noun / data.adj: its id ("n04964977"), whether it is
// an adjective satellite, and its pointers (symbol, target id).
struct Synset {
  std::string id;
  bool satellite = false;
  std::vector<std::pair<std::string, std::string>> pointers;

  std::vector<std::string> Targets(const std::string& symbol) const {
    std::vector<std::string> out;
    for (const auto& [s, t] : pointers)
      if (s == symbol) out.push_back(t);
    return out;
  }
};

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string f; in >> f;) {
    if (f == "|") break;  // the gloss follows
    out.push_back(f);
  }
  return out;
}

// The first whole line that starts at or after byte `pos` ("" at the end).
std::string LineFrom(std::ifstream& in, std::streamoff pos) {
  in.clear();
  in.seekg(pos > 0 ? pos - 1 : 0);
  std::string line;
  if (pos > 0) std::getline(in, line);  // the rest of the line holding byte pos - 1
  if (!std::getline(in, line)) return "";
  return line;
}

// The index line of `lemma` in a sorted WordNet index file (binary search; the
// licence lines at the top start with a space and sort first).
std::optional<std::string> IndexLine(const std::string& path, const std::string& lemma) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  in.seekg(0, std::ios::end);
  std::streamoff lo = 0, hi = in.tellg();
  auto key = [](const std::string& line) { return line.substr(0, line.find(' ')); };
  while (lo < hi) {
    std::streamoff mid = lo + (hi - lo) / 2;
    std::string line = LineFrom(in, mid);
    if (!line.empty() && key(line) < lemma) lo = mid + 1;
    else hi = mid;
  }
  std::string line = LineFrom(in, lo);
  if (line.empty() || key(line) != lemma) return std::nullopt;
  return line;
}

class Reader {
 public:
  explicit Reader(const std::string& dir) : dir_(dir) {}

  // The first `n` synsets of `word` as a noun and as an adjective.
  std::vector<Synset> Senses(const std::string& word, int n) {
    std::vector<Synset> out;
    for (const char* part : {"noun", "adj"}) {
      auto line = IndexLine(dir_ + "/index." + part, word);
      if (!line) continue;
      std::vector<std::string> f = Fields(*line);
      if (f.size() < 4) continue;
      const size_t synsets = std::stoul(f[2]), pointers = std::stoul(f[3]);
      const size_t first = 4 + pointers + 2;  // after the pointer symbols, sense_cnt and tagsense_cnt
      for (size_t i = 0; i < synsets && static_cast<int>(i) < n && first + i < f.size(); ++i)
        if (auto s = Read(std::string(1, part[0]) + f[first + i])) out.push_back(*s);
    }
    return out;
  }

  // The synset with id `id` ("n" or "a", then the data file's byte offset).
  std::optional<Synset> Read(const std::string& id) {
    if (id.size() < 2) return std::nullopt;
    std::ifstream& in = id[0] == 'n' ? noun_ : adj_;
    if (!in.is_open()) in.open(dir_ + (id[0] == 'n' ? "/data.noun" : "/data.adj"), std::ios::binary);
    in.clear();
    in.seekg(std::stoll(id.substr(1)));
    std::string line;
    if (!std::getline(in, line)) return std::nullopt;
    std::vector<std::string> f = Fields(line);
    if (f.size() < 5 || f[0] != id.substr(1)) return std::nullopt;
    Synset s;
    s.id = id;
    s.satellite = f[2] == "s";
    const size_t words = std::stoul(f[3], nullptr, 16);
    size_t at = 4 + 2 * words;
    if (at >= f.size()) return s;
    const size_t pointers = std::stoul(f[at++]);
    for (size_t p = 0; p < pointers && at + 3 < f.size(); ++p, at += 4) {
      const char part = f[at + 2] == "s" ? 'a' : f[at + 2][0];
      s.pointers.push_back({f[at], std::string(1, part) + f[at + 1]});
    }
    return s;
  }

  // An adjective's cluster head (itself when it is one).
  std::string Head(const Synset& s) {
    if (!s.satellite) return s.id;
    auto heads = s.Targets("&");
    return heads.empty() ? s.id : heads.front();
  }

  // Hypernyms (and instance hypernyms) of a noun synset up to two steps up.
  std::set<std::string> Ancestors(const Synset& s) {
    std::set<std::string> out;
    for (const char* symbol : {"@", "@i"})
      for (const std::string& parent : s.Targets(symbol)) {
        out.insert(parent);
        if (auto p = Read(parent))
          for (const std::string& grand : p->Targets("@")) out.insert(grand);
      }
    return out;
  }

  // The attribute nouns an adjective head is a value of ('='), with their hypernyms.
  std::set<std::string> Attributes(const std::string& head_id) {
    std::set<std::string> out;
    auto head = Read(head_id);
    if (!head) return out;
    for (const std::string& attribute : head->Targets("=")) {
      out.insert(attribute);
      if (auto a = Read(attribute))
        for (const std::string& up : a->Targets("@")) out.insert(up);
    }
    return out;
  }

  std::vector<std::string> Antonyms(const std::string& id) {
    auto s = Read(id);
    return s ? s->Targets("!") : std::vector<std::string>{};
  }

 private:
  std::string dir_;
  std::ifstream noun_, adj_;
};

}  // namespace

Result<std::unique_ptr<WordRelations>> WordRelations::Open(const std::string& wordnet_dir) {
  for (const char* f : {"index.noun", "index.adj", "data.noun", "data.adj"})
    if (!std::ifstream(wordnet_dir + "/" + f)) return Status::NotFound(wordnet_dir + "/" + f + ": no WordNet file");
  return std::unique_ptr<WordRelations>(new WordRelations(wordnet_dir));
}

const WordRelations* WordRelations::Default() {
  static const std::unique_ptr<WordRelations> relations = [] {
    auto r = Open(kDefaultDir);
    if (r.ok()) return std::move(*r);
    spdlog::warn("new-word questions may offer siblings as synonyms: {}", r.status().message());
    return std::unique_ptr<WordRelations>();
  }();
  return relations.get();
}

template <typename Compute>
bool WordRelations::Remembered(const std::string& key, Compute compute) const {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (auto it = answers_.find(key); it != answers_.end()) return it->second;
  }
  const bool answer = compute();  // outside the lock: other queries need not wait for the files
  std::lock_guard<std::mutex> lock(mu_);
  if (answers_.size() >= kMaxRemembered) answers_.clear();
  answers_.emplace(key, answer);
  return answer;
}

bool WordRelations::MayDescribeAThing(const std::string& word) const {
  return Remembered('\n' + word, [&] {
    auto in = [&](const char* part) { return IndexLine(dir_ + "/index." + part, word).has_value(); };
    if (in("noun") || in("adj")) return true;
    return !in("verb") && !in("adv");  // unknown to WordNet altogether
  });
}

bool WordRelations::Contrasting(const std::string& a, const std::string& b) const {
  if (a == b) return false;
  return Remembered(a + '\t' + b, [&] {
    try {
      return ContrastingIn(a, b);
    } catch (const std::exception&) {  // a damaged WordNet line (std::stoul): no relation
      return false;
    }
  });
}

bool WordRelations::ContrastingIn(const std::string& a, const std::string& b) const {
  Reader reader(dir_);
  // Synonyms in any of their senses ("tin" and "can"): not contrasting.
  for (const Synset& x : reader.Senses(a, kSensesForSynonyms))
    for (const Synset& y : reader.Senses(b, kSensesForSynonyms))
      if (x.id == y.id) return false;
  const std::vector<Synset> as = reader.Senses(a, kSensesPerPart), bs = reader.Senses(b, kSensesPerPart);
  if (as.empty() || bs.empty()) return false;
  for (const Synset& x : as) {
    for (const Synset& y : bs) {
      if (x.id[0] != y.id[0]) continue;  // a noun sense and an adjective sense do not contrast
      if (x.id[0] == 'a') {
        const std::string hx = reader.Head(x), hy = reader.Head(y);
        if (hx == y.id || hy == x.id) continue;  // "weighty" is a kind of "heavy"
        if (x.satellite && y.satellite && hx == hy) return true;  // "red" and "yellow" under "chromatic"
        for (const std::string& head : {x.id, hx}) {
          const std::vector<std::string> antonyms = reader.Antonyms(head);
          if (std::find(antonyms.begin(), antonyms.end(), y.id) != antonyms.end() ||
              std::find(antonyms.begin(), antonyms.end(), hy) != antonyms.end())
            return true;  // "heavy" and "light"
        }
        // Values of one attribute: "golden" (chromatic: chromaticity) and "white"
        // (value) are both properties of colour.
        const std::set<std::string> ax = reader.Attributes(hx), ay = reader.Attributes(hy);
        if (std::any_of(ax.begin(), ax.end(), [&](const std::string& id) { return ay.count(id) > 0; })) return true;
        continue;
      }
      const auto x_up = reader.Ancestors(x), y_up = reader.Ancestors(y);
      if (x_up.count(y.id) || y_up.count(x.id)) continue;  // one names a kind of the other
      if (std::any_of(x_up.begin(), x_up.end(), [&](const std::string& id) { return y_up.count(id) > 0; }))
        return true;  // co-hyponyms: "red" and "blue" (colours), "can" and "box" (containers)
      for (const std::string& ant : x.Targets("!"))
        if (ant == y.id) return true;
    }
  }
  return false;
}

}  // namespace gda::dialog
