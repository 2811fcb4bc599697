// The office building the tasks are grounded in: rooms with their types,
// owners and properties, the people who work there, and every map fact
// (pred(arg, ...)) as read from static_facts.txt. Immutable after loading;
// safe to share between threads.
#ifndef GDA_AGENT_WORLD_OFFICE_H_
#define GDA_AGENT_WORLD_OFFICE_H_

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "agent/util/status.h"

namespace gda::world {

// One line of static_facts.txt, e.g. possesses(b, 3510).
struct Fact {
  std::string predicate;
  std::vector<std::string> args;
  int line = 0;
  std::string ToString() const;
};

struct Person {
  std::string id;            // ontology constant, e.g. "b"
  std::string display_name;  // e.g. Robert "Bob" Brown
  std::string picture;       // path relative to the office folder, e.g. people/B.png
  std::string first_name;    // lower-case first given name, e.g. "robert"
};

struct Room {
  std::string id;                  // e.g. "3414a"
  std::vector<std::string> types;  // office, lab, conference, kitchen, lounge, pod, printer
  std::string owner;               // person id, empty when nobody owns it
  std::set<std::string> properties;  // unoccupied, middle, north, east, south, west, corner, easternmost, ...
  std::string map;                 // path relative to the office folder, e.g. maps/3414a.png
};

class Office {
 public:
  // Reads people.csv and static_facts.txt under `dir` and checks them against
  // each other. Returns "file:line: what is wrong" on the first problem.
  static Result<Office> Load(const std::string& dir);

  const std::vector<Room>& rooms() const { return rooms_; }
  const std::vector<Person>& people() const { return people_; }
  const std::vector<Fact>& facts() const { return facts_; }
  const Room* FindRoom(const std::string& id) const;
  const Person* FindPerson(const std::string& id) const;
  // Facts with this predicate, in file order.
  std::vector<const Fact*> FactsOf(const std::string& predicate) const;
  // How many facts each predicate has.
  std::map<std::string, int> FactCounts() const;
  const std::string& dir() const { return dir_; }

  // Predicate name -> arity and argument kinds ('l' room, 'p' person).
  static const std::map<std::string, std::string>& KnownPredicates();

 private:
  Room* MutableRoom(const std::string& id);  // only while loading

  std::string dir_;
  std::vector<Room> rooms_;
  std::vector<Person> people_;
  std::vector<Fact> facts_;
};

// Parses "pred(a, b)"; nullopt when the text is not of that shape.
std::optional<Fact> ParseFact(const std::string& text);

}  // namespace gda::world

#endif  // GDA_AGENT_WORLD_OFFICE_H_
