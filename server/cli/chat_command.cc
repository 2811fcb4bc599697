// `gda chat`: the agent in a terminal. Role phrases are followed by what they
// refer to; object questions list the nearby objects; choice lists are
// numbered. Reads one reply per line until the task is done or input ends.
#include <iostream>

#include "agent/dialog/task_dialog.h"
#include "agent/util/strings.h"
#include "server/cli/agent_flags.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"

namespace gda::cli {

std::optional<std::vector<int>> ParseObjectList(const std::string& s);  // simulate_command.cc

class ChatCommand : public Command {
 public:
  std::string Name() const override { return "chat"; }
  std::string Synopsis() const override { return "gda chat [--model DIR] [--nearby 10,3,27,7,18,2,20,17] [--seed S]"; }
  std::string Summary() const override { return "talk to the agent in a terminal"; }
  void DefineFlags(FlagSet& flags) override {
    flags.Add("nearby", &nearby_, "objects near you, shown in concept questions (comma-separated)");
    flags.Add("seed", &seed_, "seeds the dialog's random choices");
    agent_.Define(flags);
  }
  int Run() override {
    auto nearby = ParseObjectList(nearby_);
    if (!nearby) {
      std::cerr << "gda chat: --nearby must be comma-separated object numbers\n";
      return 2;
    }
    auto model = agent_.Load();
    if (!model.ok()) return 1;
    model_ = model->get();
    dialog::TaskDialog dialog(model_, {*nearby, static_cast<uint64_t>(seed_), {}, {}});
    dialog::DialogOutput out = dialog.Open();
    std::string line;
    while (true) {
      Show(out);
      if (out.done) return 0;
      std::cout << "you> " << std::flush;
      if (!std::getline(std::cin, line)) return 0;
      auto input = Read(out, std::string(Trim(line)));
      if (!input) {
        std::cout << "(answer with an object number or 'none')\n";
        continue;
      }
      auto next = dialog.Respond(*input);
      if (!next.ok()) {
        std::cout << "(" << next.status().message() << ")\n";
        continue;
      }
      out = *next;
    }
  }

 private:
  std::string Describe(const std::string& referent) const {
    const gda::world::World& w = model_->world();
    if (const auto* p = w.office().FindPerson(referent)) return p->display_name;
    if (const auto* r = w.office().FindRoom(referent)) {
      std::string d = "room " + r->id + ", " + Join(r->types, "/");
      if (!r->owner.empty()) d += " of " + w.office().FindPerson(r->owner)->display_name;
      return d;
    }
    if (StartsWith(referent, "oidx_"))
      if (const auto* o = w.objects().Find(ParseInt(referent.substr(5)).value_or(-1))) return o->name;
    return referent;
  }
  void Show(const dialog::DialogOutput& out) const {
    std::string text = out.text;
    for (auto it = out.spans.rbegin(); it != out.spans.rend(); ++it)
      text.insert(it->end, " [" + it->role + ": " + Describe(it->referent) + "]");
    std::cout << "robot> " << text << "\n";
    if (out.expects == dialog::Expects::kObject)
      for (int o : out.objects) std::cout << "    " << o << ": " << Describe("oidx_" + std::to_string(o)) << "\n";
    for (size_t i = 0; i < out.options.size(); ++i)
      std::cout << "    " << i + 1 << ". " << Describe(out.options[i]) << "\n";
  }
  std::optional<dialog::DialogInput> Read(const dialog::DialogOutput& out, const std::string& line) const {
    using dialog::InputKind;
    if (out.expects == dialog::Expects::kObject) {
      if (ToLower(line).rfind("none", 0) == 0) return dialog::DialogInput{InputKind::kNoneOfThem, "", -1, ""};
      auto o = ParseInt(line);
      if (!o) return std::nullopt;
      return dialog::DialogInput{InputKind::kObject, "", *o, ""};
    }
    if (out.expects == dialog::Expects::kChoice) {
      auto i = ParseInt(line);
      if (i && *i >= 1 && *i <= static_cast<int>(out.options.size()))
        return dialog::DialogInput{InputKind::kChoice, "", -1, out.options[*i - 1]};
      return dialog::DialogInput{InputKind::kChoice, "", -1, ""};
    }
    return dialog::DialogInput{InputKind::kText, line, -1, ""};
  }

  std::string nearby_ = "10,3,27,7,18,2,20,17";
  int seed_ = 1;
  AgentFlags agent_;
  const dialog::AgentModel* model_ = nullptr;
};

GDA_DEFINE_COMMAND_FACTORY(ChatCommand)

}  // namespace gda::cli
