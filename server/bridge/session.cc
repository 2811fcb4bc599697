#include "server/bridge/session.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>
#include <thread>

#include "server/bridge/speech_text.h"

namespace gda::bridge {
namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

// A server error the bridge cannot talk its way past.
bool Fatal(const Json& m) {
  return m.value("type", "") == "taken_over" || m.value("type", "") == "turned_away" ||
         (m.value("type", "") == "error" && m.value("fatal", false));
}

std::string ErrorWords(const Json& m) {
  return m.value("type", "") + " " + m.value("code", "") + ": " + m.value("message", "");
}

}  // namespace

BridgeSession::BridgeSession(SessionConfig config, ServerLink& server, Robot& robot, const RoomPoses& poses)
    : config_(std::move(config)), server_(server), robot_(robot), poses_(poses) {}

Status BridgeSession::Run() {
  Millis wait = config_.backoff_initial;
  while (!directory_) {
    Result<std::string> world = server_.FetchWorld();
    Json j = world.ok() ? Json::parse(*world, nullptr, false) : Json();
    if (world.ok()) {
      Result<Directory> d = Directory::FromJson(j);
      if (!d.ok()) return d.status();
      if (std::string missing = poses_.Missing(d->rooms()); !missing.empty())
        return Status::NotFound("the room poses file has no pose for room(s) " + missing + " of the server's office");
      directory_ = std::move(*d);
      break;
    }
    spdlog::warn("bridge: no office directory yet ({}); retrying in {} ms", world.status().message(), wait.count());
    std::this_thread::sleep_for(wait);
    wait = std::min(wait * 2, config_.backoff_max);
  }
  if (Status s = Resume(); !s.ok()) return s;
  while (!over_ && !input_ended_) {
    Status s = Turn();
    if (s.code() == StatusCode::kIoError) {
      spdlog::warn("bridge: lost the server ({}); reconnecting", s.message());
      if (Status r = Resume(); !r.ok()) return r;
      continue;
    }
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Status BridgeSession::Resume() {
  Millis wait = config_.backoff_initial;
  for (int attempt = 0;; ++attempt) {
    if (attempt > 0) {
      std::this_thread::sleep_for(wait);
      wait = std::min(wait * 2, config_.backoff_max);
    }
    if (Status c = server_.Connect(); !c.ok()) {
      spdlog::warn("bridge: cannot connect ({}); retrying in {} ms", c.message(), wait.count());
      continue;
    }
    Json hello = {{"type", "hello"},       {"mode", config_.mode},       {"assignment_id", config_.assignment_id},
                  {"hit_id", config_.hit_id}, {"worker_id", config_.worker_id}, {"turk_submit_to", config_.turk_submit_to}};
    if (!config_.phase.empty()) hello["phase"] = config_.phase;
    Result<Json> state = Request(hello, {"state"});
    if (state.status().code() == StatusCode::kIoError || state.status().code() == StatusCode::kNotFound) continue;
    if (!state.ok()) return state.status();
    if (state->value("type", "") != "state") return Status::Unsupported("hello refused: " + ErrorWords(*state));
    if (attempt > 0 || task_index_ >= 0) ++reconnects_;
    return Adopt(*state);
  }
}

Result<Json> BridgeSession::Request(const Json& message, const std::vector<std::string>& answers) {
  if (Status s = server_.Send(message.dump()); !s.ok()) return s;
  const auto deadline = Clock::now() + config_.reply_timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<Millis>(deadline - Clock::now());
    if (left.count() <= 0) return Status::IoError("no answer to " + message.value("type", "") + " in time");
    Result<std::string> text = server_.Receive(left);
    if (text.status().code() == StatusCode::kNotFound) continue;
    if (!text.ok()) return text.status();
    Json m = Json::parse(*text, nullptr, false);
    if (!m.is_object()) return Status::IoError("the server sent something that is not JSON");
    const std::string type = m.value("type", "");
    if (Fatal(m)) return Status::Unsupported("the server ended the session: " + ErrorWords(m));
    if (type == "error" || std::find(answers.begin(), answers.end(), type) != answers.end()) return m;
    // pongs and anything else unasked-for are skipped
  }
}

Status BridgeSession::Adopt(const Json& state) {
  stage_ = state.value("stage", "");
  shape_ = state.value("shape", "");
  task_index_ = state.value("task_index", -1);
  task_status_ = state.value("task_status", "");
  user_turns_ = state.value("user_turns", 0);
  max_turns_ = state.value("max_turns", 30);
  if (stage_ == "instructions") {
    Result<Json> next = Request({{"type", "begin"}}, {"state"});
    if (!next.ok()) return next.status();
    if (next->value("type", "") == "error") return Status::Unsupported("begin refused: " + ErrorWords(*next));
    return Adopt(*next);
  }
  if (stage_ != "tasks") {
    over_ = true;
    Speak("That was the last task. Thank you!");
    return Status::Ok();
  }
  if (shape_ == "init")
    return Status::Unsupported("the phase is an init phase (typed commands); the robot bridge serves dialog phases");
  const Json transcript = state.value("transcript", Json::array());
  if (!transcript.is_array() || transcript.empty()) return Status::IoError("the state has no transcript yet");
  const Json& last = transcript.back();
  Result<AgentTurn> turn = AgentTurnFromJson(last.value("output", Json()), last.value("turn", 0));
  if (!turn.ok()) return turn.status();
  // An input whose answer never came is resent; one the server stored is done.
  if (pending_ && turn->turn != current_.turn) pending_.reset();
  if (turn->turn != current_.turn || task_index_ != spoken_.first) pointed_.reset();
  current_ = std::move(*turn);
  return Status::Ok();
}

Status BridgeSession::Turn() {
  table_ = robot_.TableObjects();
  if (current_.done || task_status_ == "done") return Finish();
  if (task_status_ == "exited" || user_turns_ >= max_turns_) {
    Speak("We have talked about this task for a long time, so let us move on.");
    Result<Json> state = Request({{"type", "next"}}, {"state"});
    if (!state.ok()) return state.status();
    return Adopt(*state);
  }
  if (spoken_ != std::make_pair(task_index_, current_.turn)) {
    Speak(SpeakableText(current_, *directory_, table_));
    spoken_ = {task_index_, current_.turn};
  }
  if (!pending_) {
    if (Status s = Listen(); !s.ok() || input_ended_) return s;
  }
  return SendInput();
}

Status BridgeSession::Listen() {
  auto last_traffic = Clock::now();
  while (!pending_) {
    const auto since = std::chrono::duration_cast<Millis>(Clock::now() - last_traffic);
    if (since >= config_.ping_interval) {
      if (Status s = KeepAlive(); !s.ok()) return s;
      last_traffic = Clock::now();
      continue;
    }
    std::optional<RobotEvent> event = robot_.Listen(config_.ping_interval - since);
    if (!event) continue;
    if (event->kind == RobotEvent::Kind::kEnd) {
      input_ended_ = true;
      return Status::Ok();
    }
    table_ = robot_.TableObjects();
    ListenContext context{current_, *directory_, table_, pointed_, config_.min_confidence};
    Understood understood;
    if (event->kind == RobotEvent::Kind::kPointing) {
      pointed_ = event->oidx;
      if (current_.expects != "object") continue;  // kept for a later "this one"
      context.pointed = pointed_;
      understood = Interpret({"this one", 1.0}, context);
    } else {
      understood = Interpret(event->heard, context);
    }
    if (understood.input) {
      pending_ = understood.input;
    } else {
      Speak(understood.reask + " " + SpeakableText(current_, *directory_, table_));
    }
  }
  return Status::Ok();
}

Status BridgeSession::SendInput() {
  Result<Json> answer = Request({{"type", "say"}, {"turn", current_.turn + 1}, {"input", *pending_}}, {"agent"});
  if (!answer.ok()) return answer.status();
  const Json& m = *answer;
  if (m.value("type", "") == "error") {
    pending_.reset();
    // out_of_order: our idea of the turn is stale; a fresh hello brings the stored one.
    if (m.value("code", "") == "out_of_order") return Status::IoError("out of order: " + m.value("message", ""));
    spdlog::warn("bridge: the server refused the input: {}", ErrorWords(m));
    Speak("Sorry, " + m.value("text", m.value("message", "that did not work.")) + " " +
          SpeakableText(current_, *directory_, table_));
    return Status::Ok();
  }
  Result<AgentTurn> turn = AgentTurnFromJson(m.value("output", Json()), m.value("turn", current_.turn + 1));
  if (!turn.ok()) return turn.status();
  pending_.reset();
  pointed_.reset();
  current_ = std::move(*turn);
  user_turns_ = m.value("user_turns", user_turns_ + 1);
  max_turns_ = m.value("max_turns", max_turns_);
  task_status_ = m.value("task_status", task_status_);
  return Status::Ok();
}

Status BridgeSession::Finish() {
  if (!executed_.count(task_index_)) {
    if (spoken_ != std::make_pair(task_index_, current_.turn)) {
      Speak(SpeakableText(current_, *directory_, table_));
      spoken_ = {task_index_, current_.turn};
    }
    ActionRecord record;
    record.task_index = task_index_;
    record.task = current_.action;
    Result<std::vector<Step>> plan = PlanTask(current_.action, *directory_);
    if (!plan.ok()) {
      spdlog::error("bridge: cannot plan the task: {}", plan.status().message());
      Speak("I do not know how to do that task, so I will not try it.");
    } else {
      for (const Step& step : *plan) {
        StepOutcome outcome = robot_.Execute(step, poses_);
        record.steps.emplace_back(step, outcome);
        if (!outcome.ok()) {
          Speak(StepFailureText(step, outcome.result, *directory_, table_));
          break;
        }
      }
      if (record.ok()) Speak("I am done.");
    }
    executed_.insert(task_index_);
    actions_.push_back(record);
    Log(record);
  }
  if (!reported_.count(task_index_)) {
    for (const ActionRecord& record : actions_)
      if (record.task_index == task_index_) {
        if (Status s = Report(record); !s.ok()) return s;
      }
    reported_.insert(task_index_);
  }
  Result<Json> state = Request({{"type", "next"}}, {"state"});
  if (!state.ok()) return state.status();
  if (state->value("type", "") == "error") return Status::IoError("next refused: " + ErrorWords(*state));
  return Adopt(*state);
}

// The session stores what the robot did; a server without action_result
// (unknown_type) or one that refuses it does not stop the dialogs.
Status BridgeSession::Report(const ActionRecord& record) {
  Result<Json> answer =
      Request({{"type", "action_result"}, {"outcome", Outcome(record)}, {"steps", StepsJson(record)}}, {"action_recorded"});
  if (!answer.ok()) return answer.status();
  if (answer->value("type", "") == "error")
    spdlog::warn("bridge: the server did not record task {}'s outcome: {}", record.task_index, ErrorWords(*answer));
  return Status::Ok();
}

const char* BridgeSession::Outcome(const ActionRecord& record) {
  return record.ok() ? "succeeded" : record.steps.empty() ? "not_planned" : record.steps.back().second.result.c_str();
}

Json BridgeSession::StepsJson(const ActionRecord& record) {
  Json steps = Json::array();
  for (const auto& [step, out] : record.steps)
    steps.push_back({{"kind", ToString(step.kind)}, {"room", step.room}, {"object", step.object},
                     {"person", step.person}, {"result", out.result}, {"detail", out.detail}});
  return steps;
}

Status BridgeSession::KeepAlive() {
  Result<Json> pong = Request({{"type", "ping"}}, {"pong"});
  return pong.ok() ? Status::Ok() : pong.status();
}

void BridgeSession::Speak(const std::string& text) { robot_.Say(text); }

void BridgeSession::Log(const ActionRecord& record) const {
  const char* outcome = Outcome(record);
  spdlog::info("bridge: task {} of {}: {}", record.task_index, config_.assignment_id, outcome);
  if (config_.action_log.empty()) return;
  Json line = {{"assignment_id", config_.assignment_id}, {"task_index", record.task_index},
               {"task", record.task}, {"steps", StepsJson(record)}, {"outcome", outcome}};
  std::ofstream out(config_.action_log, std::ios::app);
  out << line.dump() << "\n";
  if (!out) spdlog::error("bridge: cannot append to the action log {}", config_.action_log);
}

}  // namespace gda::bridge
