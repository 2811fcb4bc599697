// HitService: the HIT after hello. Each handler runs on the worker pool and
// takes the assignment's lock; a dialog turn releases it while the agent works
// (the busy flag keeps the Dialog to one thread) and replies only from the
// store's commit callback, so no reply is ever ahead of the database.
#include <chrono>
#include <set>

#include "agent/dialog/belief_state.h"
#include "server/hit/completion_code.h"
#include "server/hit/hit_plan.h"
#include "server/hit/hit_service.h"
#include "server/hit/live_assignment.h"
#include "server/hit/stored_turn.h"
#include "server/hit/work_check.h"
#include "server/store/turn_record.h"

namespace gda::hit {

namespace {

using C = ClientErrorCode;

// True when `s` has more characters than `limit` (0: no limit of its own).
bool TooLong(const std::string& s, int limit) { return limit > 0 && CountChars(s) > static_cast<size_t>(limit); }

double MsBetween(std::chrono::steady_clock::time_point t0, std::chrono::steady_clock::time_point t1) {
  return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

// A dialog's state is saved with its opening, then at most this many turns
// apart: a restore replays at most this many stored inputs.
constexpr int kSnapshotEvery = 8;

// Action results kept per dialog (a resumed bridge reports again; nothing needs more).
constexpr int kMaxActionReports = 16;

// Whether the state after this turn is saved: every kSnapshotEvery turns and
// at the end (the closed state). The concept questions asked since the last
// snapshot reach the worker's later dialogs without one: the next task's
// context is read from the closed state (HitService::ClosingState restores the
// dialog to close it), and a worker who leaves mid-dialog has the state saved
// as they go (HitService::StateIfBehind), so only a crash before that lets
// another HIT of theirs ask one of those questions again.
bool TakesSnapshot(int turn, int state_turn, const dialog::DialogOutput& out) {
  return out.done || turn - state_turn >= kSnapshotEvery;
}

// A dialog row's snapshot as a tree (the service keeps it as text).
nlohmann::json SavedState(const store::DialogRow& d) {
  return d.state_text.empty() ? d.state : nlohmann::json::parse(d.state_text, nullptr, /*allow_exceptions=*/false);
}

// The facts of d's state, parsed only when its text is not the one they were read from.
const StateFacts& FactsOf(HitService::Live& live, const store::DialogRow& d) {
  StateFacts& f = live.state_facts[d.id];
  if (d.state_text.empty() || f.text != d.state_text) {
    const nlohmann::json s = SavedState(d);
    f = {d.state_text, dialog::IsClosedState(s), dialog::ConceptQuestionsAsked(s)};
  }
  return f;
}

StateFacts FactsOfTree(const nlohmann::json& state) {
  return {std::string(), dialog::IsClosedState(state), dialog::ConceptQuestionsAsked(state)};
}

// (*record)[key] moved out of the record, or make() when the record lacks it.
template <typename Make>
nlohmann::json TakeMember(nlohmann::json* record, const char* key, Make make) {
  if (!record->is_object()) return make();
  auto it = record->find(key);
  if (it == record->end()) return make();
  nlohmann::json value = std::move(*it);
  record->erase(it);
  return value;
}

nlohmann::json ActionJson(const std::optional<world::Task>& action) {
  if (!action) return nullptr;
  nlohmann::json j = {{"action", action->action}};
  for (const auto& [role, value] : action->roles) j[role] = value;
  return j;
}

}  // namespace

// The transcript as JSON text: each turn's input and output are the JSON texts the store keeps.
void WriteTranscript(const std::vector<TranscriptTurn>& turns, std::string* out) {
  out->push_back('[');
  for (const TranscriptTurn& t : turns) {
    if (out->back() != '[') out->push_back(',');
    out->append(R"({"turn":)").append(std::to_string(t.turn)).append(R"(,"input":)");
    out->append(t.input.empty() ? "null" : t.input).append(R"(,"output":)");
    out->append(t.output.empty() ? "null" : t.output).push_back('}');
  }
  out->push_back(']');
}

Status HitService::EnsureDialog(Live& live, const store::Store::Job& first, std::optional<Status>* first_status) {
  store::DialogRow* d = live.current();
  if (!d || live.phase.shape == "init" || live.dialog || d->status == "done" || d->status == "exited")
    return Status::Ok();
  if (!live.agent) return Status::Unsupported("agent not ready");
  if (d->turns == 0) {
    const auto t0 = options_.clock();
    dialog::DialogContext context{live.phase.nearby, static_cast<uint64_t>(live.row.seed) * 31 + d->position, {}, {}};
    // The session's earlier dialogs' concept questions are not asked again.
    for (const store::DialogRow& earlier : live.dialogs)
      if (earlier.position < d->position)
        for (const std::string& key : FactsOf(live, earlier).concept_questions) context.asked_before.push_back(key);
    context.asked_of_worker = live.asked_of_worker;
    auto started = live.agent->StartDialog(context);
    if (!started.ok()) return started.status();
    std::unique_ptr<dialog::Dialog> dlg = std::move(*started);
    dialog::DialogOutput out = dlg->Open();
    store::TurnWrite w;
    w.dialog = d->id;
    w.turn = 0;
    w.session = live.session_id;
    w.output = dialog::ToJson(out);
    w.record = dlg->TakeTurnRecord();
    w.state_text = dlg->SaveState().dump();
    w.received_at = store::NowIso();
    w.agent_ms = MsBetween(t0, options_.clock());
    w.dialog_status = out.done ? "done" : "open";
    Status stored = store_.Run([&](store::Database& db) {
      if (first) GDA_RETURN_IF_ERROR(first(db));
      return store::InsertTurn(db, w);
    });
    if (first_status) *first_status = stored;
    GDA_RETURN_IF_ERROR(stored);
    if (std::optional<DialogTally>* tally = live.tally_of(d->id)) {
      *tally = DialogTally{};
      (*tally)->Add(0, nullptr, nullptr, w.output, w.record);
    }
    d->turns = 1;
    d->status = w.dialog_status;
    d->state_text = std::move(w.state_text);
    d->state = nullptr;
    d->state_turn = 0;
    live.transcript = {{0, "null", w.output.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)}};
    live.last_output = std::move(w.output);
    live.dialog = std::move(dlg);
    return Status::Ok();
  }
  auto restored = live.agent->RestoreDialog(SavedState(*d));
  if (!restored.ok()) return restored.status();
  // The turns after the snapshot, replayed from their stored inputs; each must
  // give the output stored with it, or the restore is not exact and refused.
  int next = d->state_turn + 1;
  for (const TranscriptTurn& t : live.transcript) {
    const int n = t.turn;
    if (n <= d->state_turn) continue;
    const std::string where = "dialog " + std::to_string(d->id) + " turn " + std::to_string(n);
    if (n != next) return Status::Corruption(where + ": stored turns are not consecutive");
    auto input = dialog::InputFromJson(nlohmann::json::parse(t.input, nullptr, /*allow_exceptions=*/false));
    if (!input.ok()) return Status::Corruption(where + ": stored input: " + input.status().message());
    auto out = (*restored)->Respond(*input);
    if (!out.ok()) return Status::Corruption(where + ": replay refused the input: " + out.status().message());
    if (dialog::ToJson(*out) != nlohmann::json::parse(t.output, nullptr, /*allow_exceptions=*/false))
      return Status::Corruption(where + ": replay gave another output than the one stored");
    ++next;
  }
  if (next != d->turns)
    return Status::Corruption("dialog " + std::to_string(d->id) + ": " + std::to_string(d->turns - next) +
                              " stored turns missing after the snapshot");
  live.dialog = std::move(*restored);
  return Status::Ok();
}

nlohmann::json HitService::StateIfBehind(Live& live, bool restore) {
  store::DialogRow* d = live.current();
  if (!d || live.phase.shape == "init" || d->turns == 0 || d->state_turn >= d->turns - 1) return nullptr;
  if (!live.dialog && (!restore || !EnsureDialog(live).ok())) return nullptr;  // the stored snapshot and turns stay
  return live.dialog ? live.dialog->SaveState() : nlohmann::json();
}

nlohmann::json HitService::ClosingState(Live& live) {
  store::DialogRow* d = live.current();
  if (!d || live.phase.shape == "init" || d->turns == 0) return nullptr;
  // Closed already: its last turn ended the task and stored the closed state.
  if (d->state_turn >= d->turns - 1 && FactsOf(live, *d).closed) return nullptr;
  // A dialog left mid-task is restored once to close it; a state saved before
  // closed states existed (a done dialog is never restored) stays as it is.
  if (!live.dialog && (!EnsureDialog(live).ok() || !live.dialog)) return nullptr;
  return live.dialog->ClosedState();
}

// Written as text, not built as a tree: it goes out at every page load, task and survey.
std::string HitService::StateMessage(const Live& live) const {
  auto& l = const_cast<Live&>(live);
  const store::DialogRow* d = l.current();
  const bool init = live.phase.shape == "init";
  auto field = [](const char* name, std::string* out) { out->append(",\"").append(name).append("\":"); };
  std::string out = R"({"type":"state","mode":)";
  store::WriteJsonString(live.row.mode, &out);
  field("assignment_id", &out);
  store::WriteJsonString(live.row.mode == "pilot" ? live.row.assignment_id.substr(6) : live.row.assignment_id, &out);
  field("stage", &out);
  store::WriteJsonString(live.row.stage, &out);
  field("shape", &out);
  store::WriteJsonString(live.phase.shape, &out);
  field("task_index", &out);
  out.append(std::to_string(live.row.task_index));
  field("tasks", &out);
  out.push_back('[');
  for (const store::DialogRow& t : live.dialogs) {
    if (out.back() != '[') out.push_back(',');
    WriteTaskView(world_, t, &out);
  }
  out.push_back(']');
  field("transcript", &out);
  if (d) WriteTranscript(live.transcript, &out);
  else out.append("[]");
  field("agent_ready", &out);
  out.append(init || live.agent != nullptr ? "true" : "false");
  field("max_turns", &out);
  out.append(std::to_string(live.phase.max_turns));
  field("user_turns", &out);
  out.append(std::to_string(l.user_turns()));
  field("task_status", &out);
  store::WriteJsonString(d ? d->status : "", &out);
  field("busy", &out);
  out.append(live.busy ? "true" : "false");
  field("nearby", &out);
  out.push_back('[');
  for (size_t i = 0; i < live.phase.nearby.size(); ++i) {
    if (i) out.push_back(',');
    out.append(std::to_string(live.phase.nearby[i]));
  }
  out.push_back(']');
  field("survey_items", &out);
  out.push_back('[');
  for (size_t i = 0; i < store::kSurveyItems.size(); ++i) {
    if (i) out.push_back(',');
    store::WriteJsonString(store::kSurveyItems[i], &out);
  }
  out.push_back(']');
  if (live.row.stage == "submitted") {
    field("completion_code", &out);
    store::WriteJsonString(live.row.completion_code, &out);
    if (!live.work.is_null()) {
      field("work", &out);
      out.append(live.work.dump(-1, ' ', false, Json::error_handler_t::replace));
    }
    if (live.row.mode == "mturk" && !live.row.completion_code.empty()) {
      field("submit_url", &out);
      store::WriteJsonString(live.row.turk_submit_to + "/mturk/externalSubmit", &out);
    }
  }
  out.push_back('}');
  return out;
}

HandlerResult HitService::HandleBegin(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json&) {
  std::lock_guard<std::mutex> lock(live->mu);
  if (live->conn != conn) return ClientError{C::kTakenOver, "this HIT continues in another tab"};
  if (live->row.stage != "instructions")
    return ClientError{C::kOutOfOrder, "begin is only valid on the instructions; the HIT is at " + live->row.stage};
  const int64_t id = live->row.id;
  auto begin = [id](store::Database& db) { return store::SetStage(db, id, "tasks", 0); };
  // In memory first, so that the first task's opening commits with the stage; undone when the store refuses.
  const int index_before = live->row.task_index;
  live->row.stage = "tasks";
  live->row.task_index = 0;
  live->transcript.clear();
  std::optional<Status> stored_with_opening;
  Status e = EnsureDialog(*live, begin, &stored_with_opening);
  Status s = stored_with_opening ? *stored_with_opening : store_.Run(begin);
  if (!s.ok()) {
    live->row.stage = "instructions";
    live->row.task_index = index_before;
    live->dialog.reset();
    return FromStatus(s, StatusSource::kStore);
  }
  if (!e.ok() && e.code() != StatusCode::kUnsupported) Send(conn, FromStatus(e, StatusSource::kAgent));
  conn->Send(StateMessage(*live));
  return std::nullopt;
}

HandlerResult HitService::HandleSay(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg) {
  const auto t0 = options_.clock();
  const std::string received_at = store::NowIso();
  std::unique_lock<std::mutex> lock(live->mu);
  return SayLocked(conn, live, msg, lock, t0, received_at);
}

HandlerResult HitService::SayLocked(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg,
                                    std::unique_lock<std::mutex>& lock, std::chrono::steady_clock::time_point t0,
                                    const std::string& received_at) {
  if (live->conn != conn) return ClientError{C::kTakenOver, "this HIT continues in another tab"};
  store::DialogRow* d = live->current();
  if (!d || live->phase.shape == "init") return ClientError{C::kOutOfOrder, "there is no dialog to talk to right now"};
  if (!live->agent) return ClientError{C::kAgentNotReady, "the agent is not ready yet; please come back later"};
  if (live->busy) return ClientError{C::kOutOfOrder, "the agent is still answering your last message; wait for it"};
  if (d->status != "open") return ClientError{C::kOutOfOrder, "this task's dialog is over; send next"};
  if (!msg.contains("turn") || !msg["turn"].is_number_integer())
    return ClientError{C::kBadMessage, "say needs an integer \"turn\" (the turn this input makes)"};
  // As sent: read with get<int>(), 2^32 + n would pass as turn n.
  const std::optional<int> sent = dialog::IntIfFits(msg["turn"]);
  if (sent != d->turns)
    return ClientError{C::kOutOfOrder, "this input would be turn " + msg["turn"].dump() + " but the dialog is at turn " +
                     std::to_string(d->turns) + "; the state message has the conversation so far"};
  const int turn = d->turns;
  auto input = dialog::InputFromJson(msg.value("input", Json()));
  if (!input.ok()) return FromStatus(input.status(), StatusSource::kInput);
  if (input->kind == dialog::InputKind::kText && input->text.empty())
    return ClientError{C::kBadInput, "text must not be empty"};
  if (input->kind == dialog::InputKind::kText && TooLong(input->text, options_.text.max_input_chars))
    return ClientError{C::kTooLarge, "text must be at most " + std::to_string(options_.text.max_input_chars) +
                                         " characters (hits/hit_text.json)"};
  if (Status e = EnsureDialog(*live); !e.ok()) return FromStatus(e, StatusSource::kAgent);
  live->busy = true;
  dialog::Dialog* dlg = live->dialog.get();
  const int64_t dialog_id = d->id, session = live->session_id;
  const int state_turn = d->state_turn;
  lock.unlock();

  auto out = dlg->Respond(*input);
  if (!out.ok()) {
    std::lock_guard<std::mutex> relock(live->mu);
    live->busy = false;
    return FromStatus(out.status(), StatusSource::kAgent);
  }
  auto w = std::make_shared<store::TurnWrite>();
  w->dialog = dialog_id;
  w->turn = turn;
  w->session = session;
  auto notes = std::make_shared<TurnNotes>();
  if (const dialog::BeliefState* belief = dlg->TurnBelief()) WriteStoredBelief(*belief, &w->stored_belief);
  if (const dialog::UnderstandingRecord* u = dlg->TurnUnderstanding()) {
    WriteStoredUnderstanding(*u, &w->stored_understanding);
    notes->text_understood = u->MadeSomethingOf();  // for the work check, which reads it in the record otherwise
  }
  w->record = dlg->TakeTurnRecordBare();
  // The record holds the turn's input and output as dialog::ToJson made them
  // (TaskDialog): moved out, not built a second time; the store keeps them in
  // their own columns and never in the record (turn_record.h).
  w->input = TakeMember(&w->record, "input", [&] { return dialog::ToJson(*input); });
  // Dumped once: the store keeps this text and the transcript holds it.
  w->input_text = w->input.dump(-1, ' ', false, Json::error_handler_t::replace);
  w->output = TakeMember(&w->record, "output", [&] { return dialog::ToJson(*out); });
  // Dumped once: the store keeps this text and the reply carries it.
  w->output_text = w->output.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (TakesSnapshot(turn, state_turn, *out)) {
    const nlohmann::json state = out->done ? dlg->ClosedState() : dlg->SaveState();
    w->state_text = state.dump();
    // A closed state is what later dialogs read (a mid-dialog one, tens of KB, is not kept twice).
    if (out->done) notes->facts = FactsOfTree(state);
  }
  w->received_at = received_at;
  w->agent_ms = MsBetween(t0, options_.clock());
  w->dialog_status = out->done ? "done" : "open";
  w->row_status = "open";  // checked above: a turn is only said to an open dialog
  w->chosen = ActionJson(out->action);
  // This thread holds no lock here: it may commit the turn itself (SubmitHere).
  store_.SubmitHere([w](store::Database& db) { return store::InsertTurn(db, *w); },
                [this, live, w, t0, notes](const Status& s) {
                  // On the store's thread (or this one). The assignment's lock only when free: a
                  // handler holding it may be waiting for this very writer
                  // (Advance), so then the pool finishes the turn.
                  std::unique_lock<std::mutex> relock(live->mu, std::try_to_lock);
                  if (relock.owns_lock()) return FinishTurn(*live, *w, t0, s, notes.get());
                  pool_.Post([this, live, w, t0, s, notes] {
                    std::lock_guard<std::mutex> wait(live->mu);
                    FinishTurn(*live, *w, t0, s, notes.get());
                  });
                });
  return std::nullopt;
}

void HitService::FinishTurn(Live& live, store::TurnWrite& w, std::chrono::steady_clock::time_point t0, const Status& s,
                            TurnNotes* notes) {
  live.busy = false;
  store::DialogRow* cur = live.current();
  if (!s.ok() || !cur || cur->id != w.dialog) {
    if (std::optional<DialogTally>* tally = s.ok() ? live.tally_of(w.dialog) : nullptr) tally->reset();  // stored, not tallied
    live.dialog.reset();  // the next turn restores from the last stored state
    const ClientError e = FromStatus(s.ok() ? Status::IoError("task moved on") : s, StatusSource::kStore);
    if (live.conn) Send(live.conn, e);
    return;
  }
  cur->turns = w.turn + 1;
  cur->status = w.dialog_status;
  if (!w.state_text.empty()) {
    if (notes->facts) notes->facts->text = w.state_text, live.state_facts[cur->id] = std::move(*notes->facts);
    cur->state_text = std::move(w.state_text);
    cur->state = nullptr;
    cur->state_turn = w.turn;
  }
  // Written directly: the output's text is the one stored; the rest are numbers and fixed words.
  std::string reply = R"({"type":"agent","turn":)";
  reply.append(std::to_string(w.turn)).append(R"(,"output":)").append(w.output_text);
  reply.append(R"(,"user_turns":)").append(std::to_string(live.user_turns()));
  reply.append(R"(,"max_turns":)").append(std::to_string(live.phase.max_turns));
  reply.append(R"(,"task_status":")").append(cur->status).append("\"}");
  SendToLive(live, reply);
  if (std::optional<DialogTally>* tally = live.tally_of(w.dialog); tally && *tally) {
    if (!live.transcript.empty() && live.transcript.back().turn == w.turn - 1)
      (*tally)->Add(w.turn, w.input, live.last_output, w.output, w.record, notes->text_understood);
    else
      tally->reset();  // the transcript does not hold the turn before: the survey reads the turns back
  }
  live.transcript.push_back({w.turn, std::move(w.input_text), std::move(w.output_text)});
  live.last_output = std::move(w.output);
  metrics_.Increment("gda_turns_total");
  metrics_.Observe("gda_turn_latency_seconds", MsBetween(t0, options_.clock()) / 1000.0);
}

HandlerResult HitService::HandleInitAnswer(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg) {
  std::lock_guard<std::mutex> lock(live->mu);
  if (live->conn != conn) return ClientError{C::kTakenOver, "this HIT continues in another tab"};
  store::DialogRow* d = live->current();
  if (!d || live->phase.shape != "init")
    return ClientError{C::kOutOfOrder, "init_answer is only valid in an initialization phase's task"};
  auto text = [&msg](const char* key) {
    auto it = msg.find(key);
    return it != msg.end() && it->is_string() ? it->get<std::string>() : std::string();
  };
  const std::string command = text("command"), rephrasing = text("rephrasing");
  if (command.empty() || rephrasing.empty())
    return ClientError{C::kBadInput, "init_answer needs \"command\" and \"rephrasing\", neither empty"};
  if (TooLong(command, options_.text.max_input_chars) || TooLong(rephrasing, options_.text.max_input_chars))
    return ClientError{C::kTooLarge, "init_answer's command and rephrasing must each be at most " +
                                         std::to_string(options_.text.max_input_chars) + " characters"};
  const int64_t id = d->id;
  Status s = store_.Run([&](store::Database& db) { return store::SaveInitAnswer(db, id, command, rephrasing); });
  if (!s.ok()) return FromStatus(s, StatusSource::kStore);
  d->status = "answered";
  if (Status a = Advance(*live, "answered"); !a.ok()) return FromStatus(a, StatusSource::kStore);
  conn->Send(StateMessage(*live));
  return std::nullopt;
}

Status HitService::Advance(Live& live, const std::string& finished_status) {
  store::DialogRow* d = live.current();
  const int64_t assignment = live.row.id, dialog_id = d->id;
  const bool mark = d->status != finished_status;
  const int next = live.row.task_index + 1;
  const std::string stage = next >= static_cast<int>(live.dialogs.size()) ? "survey" : "tasks";
  // The dialog's closed state is its snapshot from now on: the next task's context reads its asked questions.
  nlohmann::json closing = ClosingState(live);
  std::string state = closing.is_null() ? std::string() : closing.dump();
  if (!state.empty()) {
    StateFacts facts = FactsOfTree(closing);
    facts.text = state;
    live.state_facts[dialog_id] = std::move(facts);  // (a state the store refuses is not this dialog's text)
  }
  d = live.current();
  const int state_turn = d->turns - 1;
  const int stage_index = stage == "survey" ? live.row.task_index : next;
  auto move_on = [&](store::Database& db) {
    if (!state.empty()) GDA_RETURN_IF_ERROR(store::SaveDialogStateText(db, dialog_id, state, state_turn));
    if (mark) GDA_RETURN_IF_ERROR(store::SetDialogStatus(db, dialog_id, finished_status));
    return store::SetStage(db, assignment, stage, stage_index);
  };
  // The move is made in memory first and the next task's dialog opened from it
  // (its context reads the closed state), so that one transaction stores both;
  // undone when the store refuses.
  const store::DialogRow before = *d;
  const std::string stage_before = live.row.stage;
  const int index_before = live.row.task_index;
  std::unique_ptr<dialog::Dialog> dialog_before = std::move(live.dialog);
  std::vector<TranscriptTurn> transcript_before = std::move(live.transcript);
  Json last_output_before = std::move(live.last_output);
  d->status = finished_status;
  if (!state.empty()) {
    d->state_text = state;
    d->state = nullptr;
    d->state_turn = state_turn;
  }
  live.row.stage = stage;
  if (stage == "tasks") live.row.task_index = next;
  live.transcript.clear();
  std::optional<Status> stored_with_opening;
  Status e = EnsureDialog(live, move_on, &stored_with_opening);
  // No opening stored (none to open, or the agent could not start it): the move alone.
  Status s = stored_with_opening ? *stored_with_opening : store_.Run(move_on);
  if (!s.ok()) {
    live.dialogs[index_before] = before;
    live.row.stage = stage_before;
    live.row.task_index = index_before;
    live.dialog = std::move(dialog_before);
    live.transcript = std::move(transcript_before);
    live.last_output = std::move(last_output_before);
    return s;
  }
  return e.code() == StatusCode::kUnsupported ? Status::Ok() : e;
}

HandlerResult HitService::HandleNext(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json&) {
  std::lock_guard<std::mutex> lock(live->mu);
  if (live->conn != conn) return ClientError{C::kTakenOver, "this HIT continues in another tab"};
  store::DialogRow* d = live->current();
  if (!d) return ClientError{C::kOutOfOrder, "next is only valid during the tasks; the HIT is at " + live->row.stage};
  if (live->busy) return ClientError{C::kOutOfOrder, "the agent is still answering your last message; wait for it"};
  std::string status;
  if (d->status == "done" || d->status == "answered") status = d->status;
  else if (live->phase.shape != "init" && d->status == "open" && live->user_turns() >= live->phase.max_turns)
    status = "exited";  // the original's "End task and take survey" after 30 turns
  else
    return ClientError{C::kOutOfOrder, "this task is not finished; next comes after the dialog ends or after " +
                                           std::to_string(live->phase.max_turns) + " turns"};
  if (Status a = Advance(*live, status); !a.ok()) return FromStatus(a, StatusSource::kStore);
  conn->Send(StateMessage(*live));
  return std::nullopt;
}

// A robot bridge reports what it did for the dialog's final task, between the
// agent's last turn and next; the store keeps every report.
HandlerResult HitService::HandleActionResult(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg) {
  std::lock_guard<std::mutex> lock(live->mu);
  if (live->conn != conn) return ClientError{C::kTakenOver, "this HIT continues in another tab"};
  store::DialogRow* d = live->current();
  if (!d || d->status != "done")
    return ClientError{C::kOutOfOrder, "action_result comes after a dialog ended with an action, before next"};
  static const std::set<std::string> kOutcomes = {"succeeded", "failed", "preempted", "timed_out", "not_planned"};
  auto outcome = msg.find("outcome");
  auto steps = msg.find("steps");
  if (outcome == msg.end() || !outcome->is_string() || !kOutcomes.count(outcome->get<std::string>()) ||
      (steps != msg.end() && !steps->is_array()))
    return ClientError{C::kBadMessage,
                       "action_result needs \"outcome\" (succeeded, failed, preempted, timed_out or not_planned) and "
                       "\"steps\", an array"};
  const std::string outcome_text = outcome->get<std::string>();
  const std::string steps_text = steps == msg.end() ? "[]" : steps->dump(-1, ' ', false, Json::error_handler_t::replace);
  const int64_t dialog_id = d->id, session = live->session_id;
  const std::string at = store::NowIso();
  bool full = false;
  Status s = store_.Run([&](store::Database& db) {
    // A bridge that resumed may report a dialog again; a page that sends reports forever may not fill the disk.
    auto count = db.PrepareCached("SELECT COUNT(*) FROM action_results WHERE dialog = ?");
    if (!count.ok()) return count.status();
    count->Bind(1, dialog_id);
    if (!count->Step()) return count->status().ok() ? Status::Corruption("action_results: COUNT gave no row") : count->status();
    if ((full = count->ColumnInt(0) >= kMaxActionReports)) return Status::Ok();
    auto st = db.PrepareCached(
        "INSERT INTO action_results(dialog, session, outcome, steps, reported_at) VALUES (?, ?, ?, ?, ?)");
    if (!st.ok()) return st.status();
    return st->Bind(1, dialog_id).Bind(2, session).Bind(3, outcome_text).Bind(4, steps_text).Bind(5, at).Run();
  });
  if (!s.ok()) return FromStatus(s, StatusSource::kStore);
  if (full)
    return ClientError{C::kRateLimited, "this dialog already has " + std::to_string(kMaxActionReports) +
                                            " action results; no more are kept"};
  conn->Send(Json{{"type", "action_recorded"}, {"task_index", live->row.task_index}}.dump());
  return std::nullopt;
}

HandlerResult HitService::HandleSurvey(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg) {
  std::lock_guard<std::mutex> lock(live->mu);
  if (live->conn != conn) return ClientError{C::kTakenOver, "this HIT continues in another tab"};
  if (live->row.stage != "survey")
    return ClientError{C::kOutOfOrder, "the survey comes after the tasks; the HIT is at " + live->row.stage};
  const Json answers = msg.value("answers", Json());
  if (!answers.is_object()) return ClientError{C::kBadSurvey, "survey needs an \"answers\" object"};
  store::SurveyRow survey;
  for (size_t i = 0; i < store::kSurveyItems.size(); ++i) {
    auto it = answers.find(store::kSurveyItems[i]);
    if (it == answers.end() || !it->is_number_integer() || *it < 1 || *it > 7)
      return ClientError{C::kBadSurvey, std::string("answer \"") + store::kSurveyItems[i] + "\" must be 1 to 7"};
    survey.answers[i] = it->get<int>() - 1;  // stored 0..6 as in the original
  }
  const Json comment = msg.value("comment", Json(""));
  if (!comment.is_string() || TooLong(comment.get<std::string>(), options_.text.max_comment_chars))
    return ClientError{C::kBadSurvey, "comment must be a string of at most " +
                                          std::to_string(options_.text.max_comment_chars) + " characters"};
  survey.comment = comment.get<std::string>();
  // A code only for work done (work_check.h): the dialogs as stored decide.
  const int64_t id = live->row.id;
  std::string code;
  WorkReport work;
  // Every dialog's turns tallied as they committed: nothing to read back.
  std::vector<DialogTally> tallies;
  for (const std::optional<DialogTally>& t : live->tallies)
    if (t) tallies.push_back(*t);
  const bool tallied = tallies.size() == live->dialogs.size();
  Status s = store_.Run([&](store::Database& db) -> Status {
    if (tallied) {
      work = CheckTalliedWork(options_.work_rule, live->dialogs, tallies);
    } else {
      auto turns = LoadAllTurns(db, live->dialogs);
      if (!turns.ok()) return turns.status();
      work = CheckWork(options_.work_rule, live->dialogs, *turns);
    }
    if (work.earns_code)
      code = CompletionCode(options_.secret, live->row.assignment_id, live->row.worker_id, live->row.hit_id);
    return store::SaveSurvey(db, id, survey, code);
  });
  if (!s.ok()) return FromStatus(s, StatusSource::kStore);
  live->row.stage = "submitted";
  live->row.completion_code = code;
  live->work = work.ToJson(options_.work_rule);
  metrics_.Increment(code.empty() ? "gda_assignments_without_code_total" : "gda_assignments_submitted_total");
  conn->Send(StateMessage(*live));
  return std::nullopt;
}

}  // namespace gda::hit
