#include "agent/sim/simulated_worker.h"

#include <algorithm>

#include "agent/util/strings.h"

namespace gda::sim {

using dialog::DialogInput;
using dialog::InputKind;

SimulatedWorker::SimulatedWorker(const world::World* world, StudyCommand command)
    : world_(world), command_(std::move(command)) {
  for (const world::Annotation& a : world_->annotations()) labels_[{a.oidx, a.predicate}] = a.label;
}

std::optional<bool> SimulatedWorker::Label(const std::string& word, int oidx) const {
  auto it = labels_.find({oidx, word});
  if (it == labels_.end()) return std::nullopt;
  return it->second;
}

std::string SimulatedWorker::NameFor(const std::string& role) const {
  auto it = command_.task.roles.find(role);
  if (it == command_.task.roles.end()) return command_.command;
  const std::string& value = it->second;
  if (role == "recipient") {
    const world::Person* p = world_->office().FindPerson(value);
    return p ? p->first_name : value;
  }
  if (role == "goal" || role == "source") {
    const world::Room* room = world_->office().FindRoom(value);
    if (room && !room->owner.empty()) {
      const world::Person* owner = world_->office().FindPerson(room->owner);
      if (owner) return owner->first_name + " 's office";
    }
    return value;
  }
  // Objects have no name a worker would say: they describe it as in their command.
  return command_.command;
}

std::string SimulatedWorker::NextRoleAnswer(const std::string& role) {
  size_t& used = answers_used_[role];
  size_t seen = 0;
  for (const auto& [r, utterance] : command_.role_answers) {
    if (r != role) continue;
    if (seen++ == used) {
      ++used;
      return utterance;
    }
  }
  return NameFor(role);
}

std::optional<DialogInput> SimulatedWorker::Reply(const dialog::DialogOutput& out) {
  if (out.done || ++turns_ > kPatienceTurns) return std::nullopt;
  const dialog::QuestionInfo& q = out.question;
  const world::Task& task = command_.task;
  auto text = [](std::string t) { return DialogInput{InputKind::kText, std::move(t), -1, ""}; };
  auto yes_no = [](bool yes) { return DialogInput{yes ? InputKind::kYes : InputKind::kNo, "", -1, ""}; };
  auto confirm = [&](bool right) {
    if (right && wrong_noes_ > 0) {
      --wrong_noes_;
      return yes_no(false);
    }
    return yes_no(right);
  };
  auto value_of = [&](const std::string& role) {
    if (role == "action") return task.action;
    auto it = task.roles.find(role);
    return it == task.roles.end() ? std::string() : it->second;
  };
  if (q.kind == "open_task" && turns_ == 1) return text(command_.command);
  if (q.kind == "open_task" || q.kind == "rephrase_task" || (q.kind == "open_role" && q.role == "action")) {
    if (rephrasings_used_ < command_.rephrasings.size()) return text(command_.rephrasings[rephrasings_used_++]);
    return text(command_.command);
  }
  if (q.kind == "open_role") return text(NextRoleAnswer(q.role));
  if (q.kind == "choose_role") {
    const std::string want = value_of(q.role);
    bool listed = std::find(out.options.begin(), out.options.end(), want) != out.options.end();
    return DialogInput{InputKind::kChoice, "", -1, listed ? want : ""};
  }
  if (q.kind == "confirm_role") return confirm(value_of(q.role) == q.value);
  if (q.kind == "confirm_task") {
    bool right = q.task.count("action") && q.task.at("action") == task.action;
    for (const std::string& role : world::RolesOf(task.action))
      right = right && q.task.count(role) && q.task.at(role) == value_of(role);
    return confirm(right);
  }
  if (q.kind == "new_word_is_perceptual") {
    const auto& preds = world_->predicates();
    return yes_no(std::find(preds.begin(), preds.end(), q.word) != preds.end());
  }
  if (q.kind == "new_word_synonym") return yes_no(false);
  if (q.kind == "concept_show") {
    for (int o : out.objects)
      if (Label(q.word, o).value_or(false)) return DialogInput{InputKind::kObject, "", o, ""};
    return DialogInput{InputKind::kNoneOfThem, "", -1, ""};
  }
  if (q.kind == "concept_yes_no") {
    int oidx = StartsWith(q.value, "oidx_") ? ParseInt(q.value.substr(5)).value_or(-1) : -1;
    return yes_no(Label(q.word, oidx).value_or(false));
  }
  return text(command_.command);
}

}  // namespace gda::sim
