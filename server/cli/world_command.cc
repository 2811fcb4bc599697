// `gda world`: loads the built-in world, checks every file, prints a summary.
#include <iostream>

#include "agent/parser/parser_model.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/world_flags.h"
#include "server/hit/hit_text.h"

namespace gda::cli {

class WorldCommand : public Command {
 public:
  std::string Name() const override { return "world"; }
  std::string Synopsis() const override { return "gda world [--json] [--world-dir DIR] [--hits-dir DIR]"; }
  std::string Summary() const override { return "load and check the built-in world, print a summary"; }
  void DefineFlags(FlagSet& flags) override {
    world_.Define(flags);
    flags.Add("json", &json_, "print the summary as JSON");
  }
  int Run() override {
    auto world = world_.Load();
    if (!world.ok()) return 1;
    nlohmann::json s = world->Summary();
    // The parsing resources gda serve builds the Initial agent from.
    size_t entries = 0, pairs = 0;
    if (Status p = parser::ParserModel::CheckSeed(world->paths().data_dir, &entries, &pairs); !p.ok()) {
      std::cerr << "gda world: " << p.message() << "\n";
      return 1;
    }
    // The HIT's words and limits, as gda serve loads them.
    auto text = hit::LoadHitText(world->paths().hits_dir + "/hit_text.json");
    if (!text.ok()) {
      std::cerr << "gda world: " << text.status().message() << "\n";
      return 1;
    }
    s["hit_text"] = {{"max_input_chars", text->max_input_chars}, {"max_comment_chars", text->max_comment_chars}};
    s["seed_lexical_entries"] = entries;
    s["seed_pairs"] = pairs;
    if (json_) {
      std::cout << s.dump(2) << "\n";
      return 0;
    }
    std::cout << "world: " << s["data_dir"].get<std::string>() << "\n"
              << "rooms: " << s["rooms"] << "  people: " << s["people"] << "  facts: " << s["facts"] << "\n"
              << "objects: " << s["objects"] << " (";
    bool first = true;
    for (auto& [split, n] : s["object_splits"].items()) {
      std::cout << (first ? "" : ", ") << split << " " << n;
      first = false;
    }
    std::cout << ")\ncontexts: " << s["contexts"].size() << "\n";
    for (const auto& c : s["contexts"])
      std::cout << "  " << c["name"].get<std::string>() << ": " << c["dim"] << " dims, " << c["observations"]
                << " observations (" << c["trials_per_object"] << " trials per object)\n";
    std::cout << "seed lexicon: " << entries << " entries  seed pairs: " << pairs << "\n";
    std::cout << "hit text: inputs up to " << text->max_input_chars << " characters, comment up to "
              << text->max_comment_chars << "\n";
    std::cout << "predicates: " << s["predicates"] << "  annotations: " << s["annotations"] << " on "
              << s["annotated_objects"] << " objects\n"
              << "tasks:\n";
    for (auto& [type, splits] : s["tasks"].items()) {
      std::cout << "  " << type << ":";
      for (auto& [split, n] : splits.items()) std::cout << " " << split << " " << n;
      std::cout << "\n";
    }
    return 0;
  }

 private:
  WorldFlags world_;
  bool json_ = false;
};

GDA_DEFINE_COMMAND_FACTORY(WorldCommand)

}  // namespace gda::cli
