#include "agent/dialog/task_dialog.h"

#include <algorithm>

#include "agent/dialog/active_learning.h"
#include "agent/util/strings.h"

namespace gda::dialog {
namespace {

constexpr const char* kConceptFraming =
    "I'm still learning the meanings of some words. I'm going to ask you a few questions about these nearby "
    "objects before we continue.";
constexpr const char* kBackToTask = "Thanks. Now, back to business.";
constexpr const char* kThanks = "Thanks!";
constexpr const char* kYesNoReask = "Sorry, I didn't understand that. Please answer yes or no.";

Expects ExpectsOf(QuestionKind kind) { return Render(Question{kind}).expects; }

}  // namespace

TaskDialog::TaskDialog(const AgentModel* model, DialogContext context)
    : model_(model), context_(std::move(context)), rng_(context_.seed), concepts_(model->concepts()) {
  for (int oidx : model_->config().items) candidates_.items.push_back("oidx_" + std::to_string(oidx));
  for (const world::Person& p : model_->world().office().people()) candidates_.people.push_back(p.id);
  for (const world::Room& r : model_->world().office().rooms()) candidates_.rooms.push_back(r.id);
  initial_belief_ = BeliefState(candidates_, model_->config().belief);
  belief_ = initial_belief_;
  inherited_.insert(context_.asked_before.begin(), context_.asked_before.end());
  inherited_.insert(context_.asked_of_worker.begin(), context_.asked_of_worker.end());
  asked_ = inherited_;
  framed_before_ = std::any_of(context_.asked_before.begin(), context_.asked_before.end(),
                               [](const std::string& k) { return StartsWith(k, "concept_"); });
}

std::vector<std::string> ConceptQuestionsAsked(const nlohmann::json& saved_state) {
  std::vector<std::string> keys;
  if (!saved_state.is_object() || !saved_state.contains("asked") || !saved_state["asked"].is_array()) return keys;
  for (const auto& k : saved_state["asked"])
    if (k.is_string() && StartsWith(k.get<std::string>(), "concept_")) keys.push_back(k.get<std::string>());
  return keys;
}

bool IsClosedState(const nlohmann::json& saved_state) {
  if (!saved_state.is_object()) return false;
  auto it = saved_state.find("closed");
  return it != saved_state.end() && it->is_boolean() && it->get<bool>();
}

grounding::Grounder TaskDialog::MakeGrounder(Reading::GroundedFrom* record) const {
  return grounding::Grounder(&model_->kb(), &model_->lexicon().ontology(), grounding::GroundingOptions{model_->config().items},
                             [this, record](const std::string& pred, int oidx) {
                               const double c = concepts_.Confidence(pred, oidx);
                               if (record) {
                                 record->asked.emplace_back(pred, oidx);
                                 record->answers.push_back(c);
                               }
                               return c;
                             });
}

DialogOutput TaskDialog::Open() {
  record_ = {{"turn", 0}};
  record_belief_ = false;
  record_understanding_.reset();
  DialogOutput out = Ask(Question{QuestionKind::kOpenTask}, "");
  record_["output"] = ToJson(out);
  only_opened_ = true;
  return out;
}

Status TaskDialog::CheckInputFits(const DialogInput& in) const {
  const Expects expects = ExpectsOf(pending_.kind);
  auto refuse = [&](const std::string& wanted) {
    return Status::InvalidArgument(std::string("the agent asked for ") + wanted + ", not '" + ToString(in.kind) + "'");
  };
  switch (expects) {
    case Expects::kText:
    case Expects::kYesNo:
      if (in.kind == InputKind::kText || in.kind == InputKind::kYes || in.kind == InputKind::kNo) return Status::Ok();
      return refuse(expects == Expects::kText ? "text" : "yes, no or text");
    case Expects::kObject:
      if (in.kind == InputKind::kNoneOfThem) return Status::Ok();
      if (in.kind != InputKind::kObject) return refuse("an object or none");
      if (std::find(context_.nearby.begin(), context_.nearby.end(), in.oidx) == context_.nearby.end())
        return Status::InvalidArgument("object " + std::to_string(in.oidx) + " is not one of the nearby objects");
      return Status::Ok();
    case Expects::kChoice:
      if (in.kind == InputKind::kNoneOfThem) return Status::Ok();
      if (in.kind != InputKind::kChoice) return refuse("a choice from the list");
      if (!in.choice.empty() &&
          std::find(pending_.options.begin(), pending_.options.end(), in.choice) == pending_.options.end())
        return Status::InvalidArgument("'" + in.choice + "' is not one of the options");
      return Status::Ok();
    case Expects::kNothing:
      return Status::InvalidArgument("the dialog is over");
  }
  return Status::Ok();
}

Result<DialogOutput> TaskDialog::Respond(const DialogInput& input) {
  if (done()) return Status::InvalidArgument("the dialog is over: the agent has already performed the task");
  GDA_RETURN_IF_ERROR(CheckInputFits(input));
  only_opened_ = false;
  ++turns_;
  record_ = {{"turn", turns_}, {"question", pending_.ToJson()}, {"input", ToJson(input)}};
  record_belief_ = false;
  record_understanding_.reset();
  reply_.reset();
  size_t labels_before = labels_.size(), synonymy_before = synonymy_.size();
  switch (pending_.kind) {
    case QuestionKind::kOpenTask:
    case QuestionKind::kRephraseTask:
    case QuestionKind::kOpenRole:
      HandleTaskText(input.kind == InputKind::kText ? input.text : input.kind == InputKind::kYes ? "yes" : "no");
      break;
    case QuestionKind::kConfirmRole:
    case QuestionKind::kConfirmTask:
      HandleConfirmation(input);
      break;
    case QuestionKind::kChooseRole:
      memory_.ambiguous_open.erase(pending_.role);  // the list answered what the open answer left open
      if (input.kind == InputKind::kChoice && !input.choice.empty()) {
        Confirm(pending_.role, input.choice);  // (the action stays to be confirmed: a pick says less than a yes)
      } else if (pending_.variant == 1) {
        // None of a short list: those values are wrong.
        for (const std::string& v : pending_.options) Deny(pending_.role, v);
        // A role with few values gets its whole list next (PolicyConfig::whole_list_after_none).
        const PolicyConfig& policy = model_->config().policy;
        if (static_cast<int>(candidates_.For(pending_.role).size()) <= policy.whole_list_after_none) {
          if (pending_.role == Role::kAction) memory_.failed_open_task = std::max(memory_.failed_open_task, 2);
          int& failed = memory_.failed_open[pending_.role];
          failed = std::max(failed, policy.open_asks_before_choice);
        }
      } else if (pending_.role != Role::kAction && pending_.known.count(Role::kAction)) {
        // Nothing fits the role: the action it belongs to must be wrong, even
        // when the worker picked or confirmed it (a walk has no object; a
        // worker who picked "move" by mistake would otherwise be asked for an
        // object until the turn limit). Picked again, it comes back.
        Deny(Role::kAction, pending_.known.at(Role::kAction));
        memory_.failed_open.erase(pending_.role);
      } else {
        // None of the full list: one more open question, then the list again.
        memory_.failed_open[pending_.role] = model_->config().policy.open_asks_before_choice - 1;
      }
      break;
    case QuestionKind::kNewWordIsPerceptual:
    case QuestionKind::kNewWordSynonym: {
      Understanding u;
      std::optional<bool> yes = YesNo(input, &u);
      if (!yes) ReAsk();
      else HandleNewWordAnswer(*yes);
      break;
    }
    case QuestionKind::kConceptShow:
    case QuestionKind::kConceptYesNo:
      HandleConceptAnswer(input);
      break;
    case QuestionKind::kDone:
      break;
  }
  DialogOutput out = reply_ ? *reply_ : Next();
  nlohmann::json labels = nlohmann::json::array(), synonymy = nlohmann::json::array();
  for (size_t i = labels_before; i < labels_.size(); ++i)
    labels.push_back({{"predicate", std::get<0>(labels_[i])}, {"oidx", std::get<1>(labels_[i])},
                      {"label", std::get<2>(labels_[i])}});
  for (size_t i = synonymy_before; i < synonymy_.size(); ++i)
    synonymy.push_back({{"new_word", std::get<0>(synonymy_[i])}, {"neighbor", std::get<1>(synonymy_[i])},
                        {"answer", std::get<2>(synonymy_[i])}});
  record_["labels"] = std::move(labels);
  record_["synonymy"] = std::move(synonymy);
  record_belief_ = true;  // belief_ as it is now: TurnRecord() adds it, the server writes it itself
  record_["output"] = ToJson(out);
  return out;
}

nlohmann::json TaskDialog::TurnRecord() const {
  nlohmann::json r = record_;
  if (record_belief_) r["belief"] = belief_.ToJson();
  if (record_understanding_) r["understanding"] = record_understanding_->ToJson();
  return r;
}

nlohmann::json TaskDialog::TakeTurnRecord() {
  const bool belief = record_belief_;
  std::optional<UnderstandingRecord> understanding = std::move(record_understanding_);
  nlohmann::json r = TakeTurnRecordBare();
  if (belief) r["belief"] = belief_.ToJson();
  if (understanding) r["understanding"] = understanding->ToJson();
  return r;
}

nlohmann::json TaskDialog::TakeTurnRecordBare() {
  record_belief_ = false;
  record_understanding_.reset();
  return std::exchange(record_, nlohmann::json::object());
}

Understanding TaskDialog::UnderstandText(const std::string& text, std::optional<Role> asked_role, bool command) {
  std::lock_guard<std::mutex> lock(model_->parse_mutex());
  Reading::GroundedFrom from;  // what the grounder asks, for each reading (Replay)
  grounding::Grounder grounder = MakeGrounder(&from);
  UnderstandingOptions options;
  options.grounded_from = &from;
  options.k = model_->config().parse_k;
  options.asked_role = asked_role;
  options.command = command;
  options.extra_entries = &extra_entries_;
  options.parse_cache = &model_->parse_cache();
  Understanding u = Understand(model_->parser(), grounder, model_->kb(), text, options);
  // Words learnt in this dialog are known now.
  u.unknown_words.erase(std::remove_if(u.unknown_words.begin(), u.unknown_words.end(),
                                       [&](const std::string& w) {
                                         for (const auto& [learned, of] : learned_words_)
                                           if (learned == w) return true;
                                         return false;
                                       }),
                        u.unknown_words.end());
  record_understanding_ = UnderstandingRecord::Of(u);
  return u;
}

std::optional<bool> TaskDialog::YesNo(const DialogInput& input, Understanding* u) {
  if (input.kind == InputKind::kYes) return true;
  if (input.kind == InputKind::kNo) return false;
  *u = UnderstandText(input.text, std::nullopt);
  return u->yes_no;
}

void TaskDialog::ApplyUtterance(const Understanding& u, std::optional<Role> asked_role, double rho) {
  if (u.bx.empty()) return;
  BeliefEvent e;
  e.kind = BeliefEvent::Kind::kUtterance;
  e.rho = rho;
  e.asked_role = asked_role;
  e.readings = u.readings;
  events_.push_back(std::move(e));
  std::vector<std::pair<Role, std::string>> denied;
  for (const auto& [role, dist] : u.bx)
    for (const auto& [value, mass] : dist)
      if (belief_.denied(role, value)) denied.push_back({role, value});
  belief_.Update(u.bx, rho);
  // A denied value named again: the "no" was a slip, and the worker takes it
  // back. The denial is dropped from the history and the belief recomputed,
  // so the value has what it had before the "no" plus this utterance (the
  // lifted denial alone would leave it below the confirmation threshold).
  // Not for the action when the worker repeats words the agent had read so
  // before the "no" (the same best reading): asked "What should I do?" after
  // "You want me to go somewhere? no", a worker retypes the command, which
  // says nothing new, and taking the "no" back asked the same question again
  // (93 of 749 v2 dialogs with truthful workers). A slip is still undone by
  // other words or by a pick from the task list, which offers denied actions.
  bool retracted = false;
  for (const auto& [role, value] : denied) {
    if (belief_.denied(role, value)) continue;
    const std::string v = value;
    const Role r = role;
    if (r == Role::kAction && ReadSoBeforeDenial(r, v, u.readings)) {
      Deny(r, v);  // replays as it happened: this utterance, then the "no" again
      continue;
    }
    events_.erase(std::remove_if(events_.begin(), events_.end(),
                                 [&](const BeliefEvent& ev) {
                                   return ev.kind == BeliefEvent::Kind::kDeny && ev.role == r && ev.value == v;
                                 }),
                  events_.end());
    retracted = true;
  }
  // Grounded again (to the same groundings: the concept models have not changed
  // since the last Reground) so that every reading has its roles, as it has in
  // a dialog restored from its state, whose readings keep only their top groundings.
  if (retracted) Replay();
}

bool TaskDialog::ReadSoBeforeDenial(Role role, const std::string& value, const std::vector<Reading>& readings) const {
  // The best reading (a saved state keeps it, whatever else it drops) read the same.
  if (readings.empty()) return false;
  auto same = [&](const std::vector<Reading>& a) {
    return !a.empty() && a[0].form == readings[0].form && a[0].category == readings[0].category;
  };
  // The last denial of (role, value), then any utterance before it read the same way.
  auto deny = std::find_if(events_.rbegin(), events_.rend(), [&](const BeliefEvent& e) {
    return e.kind == BeliefEvent::Kind::kDeny && e.role == role && e.value == value;
  });
  if (deny == events_.rend()) return false;
  return std::any_of(std::next(deny), events_.rend(), [&](const BeliefEvent& e) {
    return e.kind == BeliefEvent::Kind::kUtterance && same(e.readings);
  });
}

void TaskDialog::Confirm(Role role, const std::string& value) {
  events_.push_back({BeliefEvent::Kind::kConfirm, role, value, 0, std::nullopt, {}});
  belief_.Confirm(role, value);
  // A denied task all of whose roles but one are now confirmed as they were:
  // the remaining one was what was wrong. The inference is drawn once per
  // denied task: a worker who names that value again (the "no" was a slip)
  // gets it back, and later confirmations do not deny it a second time.
  for (auto it = denied_tasks_.begin(); it != denied_tasks_.end();) {
    const auto& task = *it;
    std::optional<Role> differs;
    int unconfirmed = 0;
    for (const auto& [r, v] : task) {
      if (belief_.confirmed(r) && belief_.Top(r).first == v) continue;
      if (belief_.confirmed(r)) {
        unconfirmed = 2;  // confirmed to something else: this task is out anyway
        break;
      }
      differs = r;
      ++unconfirmed;
    }
    if (unconfirmed == 1) {
      const std::string value = task.at(*differs);
      it = denied_tasks_.erase(it);
      if (!belief_.denied(*differs, value)) Deny(*differs, value);
      continue;
    }
    ++it;
  }
}

void TaskDialog::Deny(Role role, const std::string& value) {
  events_.push_back({BeliefEvent::Kind::kDeny, role, value, 0, std::nullopt, {}});
  belief_.Deny(role, value);
}

void TaskDialog::HandleTaskText(const std::string& text) {
  std::optional<Role> asked;
  if (pending_.kind == QuestionKind::kOpenRole) asked = pending_.role;
  Understanding u = UnderstandText(text, asked, IsTaskQuestion(pending_.kind));
  const AgentConfig& config = model_->config();
  if (new_words_asked_ < config.max_new_words) {
    std::optional<NewWord> nw;
    {
      std::lock_guard<std::mutex> lock(model_->parse_mutex());
      nw = FindNewWord(u.unknown_words, words_seen_, model_->lexicon(), model_->similarity(), model_->kb(),
                       config.max_new_word_neighbours, config.new_word_min_similarity, model_->name_words(),
                       WordRelations::Default(), &config.not_property_words);
    }
    if (nw) {
      words_seen_.insert(nw->word);
      ++new_words_asked_;
      new_word_ = nw;
      neighbour_index_ = 0;
      stashed_text_ = text;
      stashed_question_ = pending_;
      Question q{QuestionKind::kNewWordIsPerceptual};
      q.word = nw->word;
      reply_ = Ask(q, "");
      return;
    }
  }
  FinishTaskText(u, pending_);
}

void TaskDialog::FinishTaskText(const Understanding& u, const Question& answered) {
  const AgentConfig& config = model_->config();
  std::optional<Role> asked;
  if (answered.kind == QuestionKind::kOpenRole) asked = answered.role;
  ApplyUtterance(u, asked, opening_answered_ ? config.belief.rho : config.belief.rho_first);
  const auto known = ConfidentRoles(belief_, config.policy);
  // Understood but not settled: most of the utterance's B_x names values of
  // the role, none of them with enough belief ("the pod": five pods; "move":
  // go, or move something). Asked again, the question says so.
  auto note_ambiguous = [&](Role role) {
    double named = 0;
    if (auto bx = u.bx.find(role); bx != u.bx.end())
      for (const auto& [value, mass] : bx->second)
        if (value != kUnknownValue) named += mass;
    if (!known.count(role) && named > 0.5) memory_.ambiguous_open.insert(role);
    else memory_.ambiguous_open.erase(role);
  };
  if (answered.kind == QuestionKind::kOpenRole) {
    if (!known.count(answered.role)) ++memory_.failed_open[answered.role];
    note_ambiguous(answered.role);
  } else if (!known.count(Role::kAction)) {
    ++memory_.failed_open_task;
    note_ambiguous(Role::kAction);
  }
  if (!opening_answered_) {
    opening_answered_ = true;
    on_topic_ = u.perceptual_predicates;
  }
}

// A yes to "You want me to go to here?" also says yes to the action the
// question was phrased with.
void TaskDialog::ConfirmActionOf(const Question& q) {
  auto action = q.known.find(Role::kAction);
  if (q.role != Role::kAction && action != q.known.end() && !belief_.confirmed(Role::kAction))
    Confirm(Role::kAction, action->second);
}

void TaskDialog::ReAsk() {
  Question q = pending_;
  ++q.variant;
  reply_ = Ask(q, kYesNoReask);
}

void TaskDialog::HandleConfirmation(const DialogInput& input) {
  Understanding u;
  std::optional<bool> yes = YesNo(input, &u);
  const double rho = model_->config().belief.rho;
  if (!yes && u.bx.empty()) return ReAsk();
  if (pending_.kind == QuestionKind::kConfirmTask) {
    if (yes && *yes) {
      for (const auto& [role, value] : pending_.known) Confirm(role, value);
      return;
    }
    memory_.task_denied = true;
    denied_tasks_.push_back(pending_.known);
  } else if (yes && *yes) {
    Confirm(pending_.role, pending_.value);
    ConfirmActionOf(pending_);
    return;
  } else {
    Deny(pending_.role, pending_.value);
  }
  // A "no" that says more ("no, to bob's office") also updates the belief.
  ApplyUtterance(u, pending_.kind == QuestionKind::kConfirmRole ? std::optional<Role>(pending_.role) : std::nullopt, rho);
}

std::optional<Question> TaskDialog::ConceptQuestionFor(const Question& task_question) {
  const AgentConfig& config = model_->config();
  // The command is tried first: the opening question and one task question
  // (what the agent made of the command) come before any concept question.
  if (!opening_answered_ || context_.nearby.empty() || concept_questions_ >= config.max_concept_questions ||
      task_questions_ < 2)
    return std::nullopt;
  const bool about_patient = (task_question.kind == QuestionKind::kOpenRole ||
                              task_question.kind == QuestionKind::kChooseRole) &&
                             task_question.role == Role::kPatient;
  const bool settled = task_question.kind == QuestionKind::kDone;
  // On-topic words serve while the object is what the agent cannot find;
  // other words only once the task is settled, when a question costs the
  // worker little (the robot is about to go).
  if (!(about_patient && !on_topic_.empty()) && !settled) return std::nullopt;
  ConceptQuestionContext ctx{&concepts_, context_.nearby, config.items, on_topic_,
                             settled && config.off_topic_questions, &asked_};
  return NextConceptQuestion(ctx, &rng_);
}

DialogOutput TaskDialog::Next() {
  Question q = NextQuestion(belief_, model_->config().policy, memory_);
  // Never the same question twice in a row: an open question is rephrased.
  if (q.Key() == last_key_) {
    if (q.kind == QuestionKind::kOpenTask) q.kind = QuestionKind::kRephraseTask;
    else q.variant = pending_.variant + 1;
  }
  if (std::optional<Question> concept_question = ConceptQuestionFor(q)) {
    // Framed once per HIT: a session's earlier dialog that asked one framed it.
    std::string preface = concept_framing_said_ || framed_before_ ? "" : kConceptFraming;
    concept_framing_said_ = true;
    in_concept_questions_ = true;
    return Ask(*concept_question, preface);
  }
  std::string preface = preface_;
  preface_.clear();
  if (in_concept_questions_) {
    in_concept_questions_ = false;
    preface = q.kind == QuestionKind::kDone ? kThanks : kBackToTask;
    // Not "Thanks. Now, back to business. Sorry, I didn't understand that."
    if (q.kind == QuestionKind::kOpenRole) q.variant = 0;
  }
  return Ask(q, preface);
}

DialogOutput TaskDialog::Ask(Question q, const std::string& preface) {
  if (q.kind == QuestionKind::kOpenTask || q.kind == QuestionKind::kRephraseTask || q.kind == QuestionKind::kOpenRole)
    ++memory_.open_asked[q.role];
  if (q.kind != QuestionKind::kConceptShow && q.kind != QuestionKind::kConceptYesNo &&
      q.kind != QuestionKind::kNewWordIsPerceptual && q.kind != QuestionKind::kNewWordSynonym)
    ++task_questions_;
  pending_ = q;
  last_key_ = q.Key();
  asked_.insert(last_key_);
  DialogOutput out = Render(q, preface);
  if (q.kind == QuestionKind::kDone) {
    world::Task task;
    task.action = q.known.count(Role::kAction) ? q.known.at(Role::kAction) : "";
    for (const auto& [role, value] : q.known)
      if (role != Role::kAction) task.roles[RoleName(role)] = value;
    out.action = task;
  }
  return out;
}

}  // namespace gda::dialog
