// A scripted, deterministic stand-in for the real agent, for tests only: asks
// "What should I do?", confirms "go to <g>here</g>" (room 3512), ends with the
// walk action on yes; "rattling" in a command starts a concept question over
// the nearby objects whose answer becomes a label in the TurnRecord. Its whole
// state is JSON, so restore is exact. `work_ms` burns CPU per turn (load tests).
#ifndef GDA_TESTS_SERVER_FAKE_AGENT_H_
#define GDA_TESTS_SERVER_FAKE_AGENT_H_

#include <chrono>
#include <memory>
#include <string>

#include "agent/dialog/dialog.h"

namespace gda::testing {

class FakeDialog : public dialog::Dialog {
 public:
  FakeDialog(nlohmann::json state, double work_ms) : state_(std::move(state)), work_ms_(work_ms) {}

  dialog::DialogOutput Open() override {
    record_ = {{"turn", 0}, {"question", "open"}};
    return Ask("What should I do?");
  }

  Result<dialog::DialogOutput> Respond(const dialog::DialogInput& in) override {
    Burn();
    const std::string step = state_["step"];
    record_ = {{"turn", state_["turns"].get<int>() + 1}, {"input", dialog::ToJson(in)}, {"asked", step}};
    dialog::DialogOutput out;
    if (step == "command") {
      if (in.kind != dialog::InputKind::kText) return Status::InvalidArgument("I asked for a command in words");
      if (in.text.find("rattling") != std::string::npos) {
        state_["step"] = "concept";
        out = Ask("Among these nearby objects, could you show me one you would use the word 'rattling' when "
                  "describing, or shake your head if there are none?");
        out.expects = dialog::Expects::kObject;
        out.objects = state_["nearby"].get<std::vector<int>>();
      } else {
        state_["step"] = "confirm";
        out = Ask("You want me to go to here?");
        out.spans.push_back({"goal", 21, 25, "3512"});
        out.expects = dialog::Expects::kYesNo;
      }
    } else if (step == "confirm") {
      if (in.kind != dialog::InputKind::kYes && in.kind != dialog::InputKind::kNo)
        return Status::InvalidArgument("I asked a yes/no question");
      if (in.kind == dialog::InputKind::kYes) {
        state_["step"] = "done";
        out = Ask("I will go to here.");
        out.spans.push_back({"goal", 13, 17, "3512"});
        out.expects = dialog::Expects::kNothing;
        out.done = true;
        out.action = world::Task{"walk", {{"goal", "3512"}}};
      } else {
        state_["step"] = "command";
        out = Ask("What should I do?");
      }
    } else if (step == "concept") {
      if (in.kind != dialog::InputKind::kObject && in.kind != dialog::InputKind::kNoneOfThem)
        return Status::InvalidArgument("I asked you to point at an object");
      nlohmann::json labels = nlohmann::json::array();
      if (in.kind == dialog::InputKind::kObject) labels.push_back({{"predicate", "rattling"}, {"oidx", in.oidx}, {"label", true}});
      else
        for (int o : state_["nearby"]) labels.push_back({{"predicate", "rattling"}, {"oidx", o}, {"label", false}});
      record_["labels"] = labels;
      state_["step"] = "command";
      out = Ask("Thanks. Now, back to business. What should I do?");
    } else {
      return Status::InvalidArgument("the dialog is over");
    }
    state_["turns"] = state_["turns"].get<int>() + 1;
    return out;
  }

  bool done() const override { return state_["step"] == "done"; }
  nlohmann::json SaveState() const override { return state_; }
  nlohmann::json TurnRecord() const override { return record_; }

 private:
  static dialog::DialogOutput Ask(const std::string& text) {
    dialog::DialogOutput out;
    out.text = text;
    return out;
  }
  void Burn() const {
    if (work_ms_ <= 0) return;
    auto until = std::chrono::steady_clock::now() + std::chrono::duration<double, std::milli>(work_ms_);
    while (std::chrono::steady_clock::now() < until) {
    }
  }

  nlohmann::json state_;
  nlohmann::json record_;
  double work_ms_;
};

class FakeAgent : public dialog::Agent {
 public:
  explicit FakeAgent(double work_ms = 0) : work_ms_(work_ms) {}
  std::string snapshot_id() const override { return "fake"; }
  Result<std::unique_ptr<dialog::Dialog>> StartDialog(const dialog::DialogContext& c) const override {
    nlohmann::json state = {{"step", "command"}, {"turns", 0}, {"nearby", c.nearby}, {"seed", c.seed}};
    return std::unique_ptr<dialog::Dialog>(new FakeDialog(state, work_ms_));
  }
  Result<std::unique_ptr<dialog::Dialog>> RestoreDialog(const nlohmann::json& state) const override {
    if (!state.is_object() || !state.contains("step")) return Status::InvalidArgument("not a fake dialog state");
    return std::unique_ptr<dialog::Dialog>(new FakeDialog(state, work_ms_));
  }

 private:
  double work_ms_;
};

}  // namespace gda::testing

#endif  // GDA_TESTS_SERVER_FAKE_AGENT_H_
