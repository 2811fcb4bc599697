#include "agent/sim/simulated_worker.h"

#include <algorithm>

#include "agent/util/strings.h"

namespace gda::sim {

using dialog::DialogInput;
using dialog::InputKind;

SimulatedWorker::SimulatedWorker(const world::World* world, StudyCommand command, const WorkerModel* model,
                                 uint64_t seed)
    : world_(world), command_(std::move(command)), model_(model), rng_(seed) {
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

bool SimulatedWorker::Chance(double p) {
  if (!model_ || p <= 0) return false;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p;
}

std::optional<DialogInput> SimulatedWorker::Reply(const dialog::DialogOutput& out) {
  if (out.done || turns_ >= kPatienceTurns) return std::nullopt;
  if (model_ && Chance(model_->QuitChance(turns_))) return std::nullopt;  // turns_ inputs given so far
  ++turns_;
  DialogInput truthful = TruthfulReply(out);
  return model_ ? Err(out, std::move(truthful)) : truthful;
}

bool SimulatedWorker::ConfirmsTheTask(const dialog::QuestionInfo& q) const {
  const world::Task& task = command_.task;
  auto value_of = [&](const std::string& role) {
    if (role == "action") return task.action;
    auto it = task.roles.find(role);
    return it == task.roles.end() ? std::string() : it->second;
  };
  if (q.kind == "confirm_role") return value_of(q.role) == q.value;
  bool right = q.task.count("action") && q.task.at("action") == task.action;
  for (const std::string& role : world::RolesOf(task.action))
    right = right && q.task.count(role) && q.task.at(role) == value_of(role);
  return right;
}

DialogInput SimulatedWorker::Err(const dialog::DialogOutput& out, DialogInput truthful) {
  const dialog::QuestionInfo& q = out.question;
  const AnswerRates& rates = model_->For(q.kind);
  if (truthful.kind != InputKind::kText && Chance(rates.off_topic.Value()))
    return DialogInput{InputKind::kText, command_.command, -1, ""};  // real workers typed their command again
  auto flip = [](DialogInput in) {
    in.kind = in.kind == InputKind::kYes ? InputKind::kNo : InputKind::kYes;
    return in;
  };
  if (q.kind == "confirm_role" || q.kind == "confirm_task") {
    const bool right = ConfirmsTheTask(q);
    if (Chance(right ? rates.denied_right.Value() : rates.confirmed_wrong.Value())) return flip(truthful);
    return truthful;
  }
  if (q.kind == "concept_yes_no") return Chance(rates.disagree.Value()) ? flip(truthful) : truthful;
  if (q.kind == "choose_role") {
    double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
    if (u < rates.no_entry.Value()) return DialogInput{InputKind::kChoice, "", -1, ""};
    if (u < rates.no_entry.Value() + rates.wrong_entry.Value()) {
      std::vector<std::string> others;
      for (const std::string& o : out.options)
        if (o != truthful.choice) others.push_back(o);
      if (!others.empty())
        return DialogInput{InputKind::kChoice, "", -1,
                           others[std::uniform_int_distribution<size_t>(0, others.size() - 1)(rng_)]};
    }
    return truthful;
  }
  if (q.kind == "concept_show") {
    if (truthful.kind == InputKind::kObject && Chance(rates.none_when_some.Value()))
      return DialogInput{InputKind::kNoneOfThem, "", -1, ""};
    // Chance(wrong_object) is the share of shown objects the majority does not call W; used
    // here as the chance of showing one when the truth is "none of them".
    if (truthful.kind == InputKind::kNoneOfThem && !out.objects.empty() && Chance(rates.wrong_object.Value()))
      return DialogInput{InputKind::kObject, "",
                         out.objects[std::uniform_int_distribution<size_t>(0, out.objects.size() - 1)(rng_)], ""};
    return truthful;
  }
  return truthful;
}

DialogInput SimulatedWorker::TruthfulReply(const dialog::DialogOutput& out) {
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
