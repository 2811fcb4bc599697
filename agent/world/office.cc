#include "agent/world/office.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "agent/util/strings.h"
#include "agent/world/csv_reader.h"

namespace gda::world {
namespace {

const std::set<std::string> kRoomTypes = {"office", "lab", "conference", "kitchen", "lounge", "pod", "printer"};

bool IsAtom(std::string_view s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// "Robert ""Bob"" Brown" -> robert; "Dr. Heidi Hughes" -> heidi.
std::string FirstName(const std::string& display) {
  for (const std::string& word : Split(display, ' ')) {
    std::string w = ToLower(Trim(word));
    if (w.empty() || w.back() == '.' || w.front() == '"') continue;
    if (w.back() == ',') w.pop_back();
    return w;
  }
  return ToLower(display);
}

}  // namespace

std::string Fact::ToString() const { return predicate + "(" + Join(args, ", ") + ")"; }

std::optional<Fact> ParseFact(const std::string& text) {
  std::string_view s = Trim(text);
  size_t open = s.find('(');
  if (open == std::string_view::npos || s.back() != ')') return std::nullopt;
  Fact fact;
  fact.predicate = std::string(Trim(s.substr(0, open)));
  if (!IsAtom(fact.predicate)) return std::nullopt;
  for (const std::string& arg : Split(s.substr(open + 1, s.size() - open - 2), ',')) {
    std::string a(Trim(arg));
    if (!IsAtom(a)) return std::nullopt;
    fact.args.push_back(a);
  }
  return fact;
}

const std::map<std::string, std::string>& Office::KnownPredicates() {
  static const std::map<std::string, std::string> kKnown = {
      {"office", "l"},    {"lab", "l"},        {"conference", "l"}, {"kitchen", "l"},  {"lounge", "l"},
      {"pod", "l"},       {"printer", "l"},    {"unoccupied", "l"}, {"middle", "l"},   {"north", "l"},
      {"east", "l"},      {"south", "l"},      {"west", "l"},       {"possesses", "pl"}, {"adjacent", "ll"},
      {"northof", "ll"},  {"southof", "ll"},   {"eastof", "ll"},    {"westof", "ll"},    {"location", "l"},
      {"corner", "l"},    {"easternmost", "l"}, {"westernmost", "l"}, {"northernmost", "l"}, {"southernmost", "l"},
      {"largest", "l"},   {"smallest", "l"},   {"tallest", "l"}};
  return kKnown;
}

Result<Office> Office::Load(const std::string& dir) {
  Office office;
  office.dir_ = dir;
  namespace fs = std::filesystem;

  auto people = ReadCsv(dir + "/people.csv", {"id", "display_name", "picture"});
  if (!people.ok()) return people.status();
  for (const CsvRow& row : people->rows) {
    Person p{row.fields[0], row.fields[1], row.fields[2], FirstName(row.fields[1])};
    if (!IsAtom(p.id)) return Status::AtLine(people->path, row.line, "person id '" + p.id + "' is not an atom");
    if (office.FindPerson(p.id)) return Status::AtLine(people->path, row.line, "duplicate person '" + p.id + "'");
    if (!fs::exists(dir + "/" + p.picture))
      return Status::AtLine(people->path, row.line, "picture '" + p.picture + "' does not exist");
    office.people_.push_back(std::move(p));
  }

  const std::string facts_path = dir + "/static_facts.txt";
  std::ifstream in(facts_path);
  if (!in) return Status::IoError(facts_path + ": cannot open file");
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    std::string_view body = Trim(line);
    if (body.empty() || body.front() == '#') continue;
    std::optional<Fact> fact = ParseFact(std::string(body));
    if (!fact) return Status::AtLine(facts_path, line_no, "expected pred(arg, ...), found '" + std::string(body) + "'");
    fact->line = line_no;
    auto known = KnownPredicates().find(fact->predicate);
    if (known == KnownPredicates().end())
      return Status::AtLine(facts_path, line_no, "unknown predicate '" + fact->predicate + "'");
    if (fact->args.size() != known->second.size())
      return Status::AtLine(facts_path, line_no, "'" + fact->predicate + "' takes " +
                                                     std::to_string(known->second.size()) + " argument(s)");
    office.facts_.push_back(std::move(*fact));
  }

  // Rooms are declared by their type facts; everything else must name a declared room.
  for (const Fact& f : office.facts_) {
    if (!kRoomTypes.count(f.predicate)) continue;
    Room* room = office.MutableRoom(f.args[0]);
    if (!room) {
      office.rooms_.push_back(Room{f.args[0], {}, "", {}, "maps/" + f.args[0] + ".png"});
      room = &office.rooms_.back();
    }
    room->types.push_back(f.predicate);
  }
  for (const Fact& f : office.facts_) {
    const std::string& kinds = KnownPredicates().at(f.predicate);
    for (size_t i = 0; i < kinds.size(); ++i) {
      bool known = kinds[i] == 'l' ? office.FindRoom(f.args[i]) != nullptr : office.FindPerson(f.args[i]) != nullptr;
      if (!known)
        return Status::AtLine(facts_path, f.line, std::string(kinds[i] == 'l' ? "room" : "person") + " '" +
                                                      f.args[i] + "' is not declared");
    }
    if (f.predicate == "possesses") {
      Room* room = office.MutableRoom(f.args[1]);
      if (!room->owner.empty() && room->owner != f.args[0])
        return Status::AtLine(facts_path, f.line, "room " + room->id + " already belongs to " + room->owner);
      room->owner = f.args[0];
    } else if (kinds == "l" && !kRoomTypes.count(f.predicate)) {
      office.MutableRoom(f.args[0])->properties.insert(f.predicate);
    }
  }
  for (const Room& room : office.rooms_) {
    if (!fs::exists(dir + "/" + room.map)) return Status::IoError(dir + "/" + room.map + ": map of room " + room.id + " is missing");
  }
  return office;
}

const Room* Office::FindRoom(const std::string& id) const {
  for (const Room& r : rooms_)
    if (r.id == id) return &r;
  return nullptr;
}

Room* Office::MutableRoom(const std::string& id) { return const_cast<Room*>(FindRoom(id)); }

const Person* Office::FindPerson(const std::string& id) const {
  for (const Person& p : people_)
    if (p.id == id) return &p;
  return nullptr;
}

std::vector<const Fact*> Office::FactsOf(const std::string& predicate) const {
  std::vector<const Fact*> out;
  for (const Fact& f : facts_)
    if (f.predicate == predicate) out.push_back(&f);
  return out;
}

std::map<std::string, int> Office::FactCounts() const {
  std::map<std::string, int> counts;
  for (const Fact& f : facts_) ++counts[f.predicate];
  return counts;
}

}  // namespace gda::world
