#include "agent/world/world_lexicon.h"

#include <algorithm>
#include <sstream>

namespace gda::world {
namespace {

// Lower-case words of a display name; quoted parts are nicknames.
struct NameParts {
  std::vector<std::string> given;  // first name and nicknames
  std::string last;
  bool doctor = false;
};

NameParts Split(const std::string& display) {
  NameParts parts;
  std::string name = display.substr(0, display.find(','));  // "Peggy Parker, Intern"
  std::vector<std::string> words;
  std::string cur;
  for (char c : name + ' ') {
    if (std::isalpha(static_cast<unsigned char>(c))) {
      cur += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!cur.empty()) {
      words.push_back(cur);
      cur.clear();
    }
  }
  if (!words.empty() && words.front() == "dr") parts.doctor = true, words.erase(words.begin());
  if (words.empty()) return parts;
  if (words.size() > 1) parts.last = words.back(), words.pop_back();
  parts.given = words;
  return parts;
}

bool OwnsARoom(const Office& office, const Person& p) {
  for (const Room& r : office.rooms())
    if (r.owner == p.id) return true;
  return false;
}

std::string OfficeForName(const std::string& name, const std::string& id) {
  return name + " :- NP : a_l(lambda y:l.(possesses(" + id + ", y)))";
}

}  // namespace

std::vector<std::string> OfficeForNameLines(const Office& office) {
  std::vector<std::string> lines;
  for (const Person& p : office.people())
    if (OwnsARoom(office, p))
      for (const std::string& name : PersonNames(p)) lines.push_back(OfficeForName(name, p.id));
  return lines;
}

std::vector<std::string> PersonNames(const Person& person) {
  NameParts parts = Split(person.display_name);
  std::vector<std::string> names;
  auto add = [&](const std::string& n) {
    if (!n.empty() && std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  };
  for (const std::string& g : parts.given) add(g);
  if (!parts.last.empty()) {
    add(parts.last);
    for (const std::string& g : parts.given) add(g + " " + parts.last);
    if (parts.doctor) add("dr " + parts.last);
  }
  std::string letter = person.id;  // people/B.png shows the letter B
  std::transform(letter.begin(), letter.end(), letter.begin(), [](unsigned char c) { return std::tolower(c); });
  if (letter.size() == 1 && std::isalpha(static_cast<unsigned char>(letter[0]))) add(letter);
  return names;
}

std::string WorldLexiconText(const Office& office) {
  std::ostringstream out;
  const std::string possessive = "lambda P:<l,t>.(a_l(lambda y:l.(and(P(y), possesses(";
  out << "# from people.csv: every name of a person, of an owner also for their office, and the\n"
         "# possessive without an apostrophe (\"daves office\", \"dave office\")\n";
  for (const Person& p : office.people()) {
    const bool owns = OwnsARoom(office, p);
    for (const std::string& name : PersonNames(p)) {
      out << name << " :- NP : " << p.id << "\n";
      if (!owns) continue;
      // The person for their office: "go to dave", "go to S", "the lounge next to richard rogue".
      out << OfficeForName(name, p.id) << "\n";
      // "daves office", "dave office", and the picture's letter: "go to D office"
      const std::string form = possessive + p.id + ", y)))))";
      out << name << " :- NP/N : " << form << "\n";
      if (name.size() > 1) out << name << "s :- NP/N : " << form << "\n";
    }
  }
  return out.str();
}

}  // namespace gda::world
