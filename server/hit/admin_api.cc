#include "server/hit/admin_api.h"

#include <spdlog/spdlog.h>

#include <map>
#include <nlohmann/json.hpp>

#include "agent/util/crypto.h"
#include "server/hit/completion_code.h"
#include "server/store/hit_tables.h"
#include "server/store/phase_tables.h"

namespace gda::hit {

using nlohmann::json;

using Kind = AdminError::Kind;

AdminApi::AdminApi(store::Store& store, std::string token, std::string secret, WorkRule rule, AgentLoader load_agent)
    : store_(store), token_(std::move(token)), secret_(std::move(secret)), rule_(rule),
      load_agent_(std::move(load_agent)) {}

std::vector<AdminApi::Route> AdminApi::Routes() {
  auto guard = [this](auto body) -> http::HttpHandler {
    return [this, body](const http::HttpRequest& req) {
      if (auto refused = Check(req)) return Respond({refused, nullptr});
      return Respond(body(req));
    };
  };
  return {
      {"GET", "/admin/api/phases", guard([this](const http::HttpRequest&) { return ListPhases(); })},
      {"POST", "/admin/api/phases", guard([this](const http::HttpRequest& r) { return CreatePhase(r); })},
      {"POST", "/admin/api/phases/open", guard([this](const http::HttpRequest& r) { return SetStatus(r, "open"); })},
      {"POST", "/admin/api/phases/close", guard([this](const http::HttpRequest& r) { return SetStatus(r, "closed"); })},
      {"GET", "/admin/api/verify", guard([this](const http::HttpRequest& r) { return Verify(r); })},
  };
}

void AdminApi::Register(http::HttpServer& server) {
  for (Route& r : Routes()) server.Route(r.method, r.path, std::move(r.handler));
}

http::HttpResponse AdminApi::Respond(const AdminResult& result) {
  if (!result.error) return http::HttpResponse::Json(result.body.dump(2) + "\n", result.status);
  static const std::map<Kind, int> kStatus = {{Kind::kBadRequest, 400},     {Kind::kUnauthorized, 401},
                                              {Kind::kForbidden, 403},      {Kind::kNotFound, 404},
                                              {Kind::kConflict, 409},       {Kind::kTooManyRequests, 429},
                                              {Kind::kInternal, 500}};
  http::HttpResponse res =
      http::HttpResponse::Json(json({{"error", result.error->message}}).dump() + "\n", kStatus.at(result.error->kind));
  if (result.error->kind == Kind::kUnauthorized) res.headers["WWW-Authenticate"] = "Bearer";
  if (result.error->kind == Kind::kTooManyRequests) res.headers["Retry-After"] = "60";
  return res;
}

AdminError AdminApi::FromStatus(const Status& status) {
  if (status.code() == StatusCode::kNotFound) return {Kind::kNotFound, status.message()};
  if (status.code() == StatusCode::kInvalidArgument) return {Kind::kBadRequest, status.message()};
  spdlog::error("admin api: {}", status.message());
  return {Kind::kInternal, "the store failed; see the server log"};
}

std::optional<http::HttpResponse> AdminApi::Authorize(const http::HttpRequest& req) {
  if (auto refused = Check(req)) return Respond({refused, nullptr});
  return std::nullopt;
}

std::optional<AdminError> AdminApi::Check(const http::HttpRequest& req) {
  if (token_.empty())
    return AdminError{Kind::kForbidden, "the admin API is off: start gda serve with --admin-token (or GDA_ADMIN_TOKEN)"};
  auto remote = req.headers.find("x-gda-remote");
  const std::string address = remote == req.headers.end() ? "" : remote->second;
  // Checked before the token, so that a blocked address learns nothing.
  if (wrong_tokens_.Blocked(address))
    return AdminError{Kind::kTooManyRequests, "too many wrong admin tokens from your address; wait a minute"};
  auto it = req.headers.find("authorization");
  if (it == req.headers.end() || !ConstantTimeEquals(it->second, "Bearer " + token_)) {
    wrong_tokens_.Allow(address);
    return AdminError{Kind::kUnauthorized, "missing or wrong bearer token"};
  }
  return std::nullopt;
}

AdminResult AdminApi::ListPhases() const {
  json out = json::array();
  Status s = store_.Run([&](store::Database& db) -> Status {
    auto phases = store::ListPhases(db);
    if (!phases.ok()) return phases.status();
    for (const store::PhaseRow& p : *phases) {
      json j = p.ToJson();
      auto progress = store::PhaseProgress(db, p.name);
      if (!progress.ok()) return progress.status();
      j["progress"] = *progress;
      out.push_back(j);
    }
    return Status::Ok();
  });
  if (!s.ok()) return {FromStatus(s), nullptr};
  return {std::nullopt, out};
}

AdminResult AdminApi::CreatePhase(const http::HttpRequest& req) const {
  json body = json::parse(req.body, nullptr, false);
  if (body.is_discarded()) return {AdminError{Kind::kBadRequest, "body is not JSON"}, nullptr};
  auto phase = store::PhaseFromJson(body);
  if (!phase.ok()) return {FromStatus(phase.status()), nullptr};
  bool exists = false;
  Status s = store_.Run([&](store::Database& db) -> Status {
    auto found = store::FindPhase(db, phase->name);
    if (!found.ok()) return found.status();
    if ((exists = found->has_value())) return Status::Ok();
    return store::InsertPhase(db, *phase);
  });
  if (!s.ok()) return {FromStatus(s), nullptr};
  if (exists) return {AdminError{Kind::kConflict, "phase '" + phase->name + "' already exists"}, nullptr};
  return {std::nullopt, phase->ToJson(), 201};
}

AdminResult AdminApi::SetStatus(const http::HttpRequest& req, const std::string& status) const {
  json body = json::parse(req.body, nullptr, false);
  std::string name = body.is_object() ? body.value("name", "") : "";
  if (name.empty()) return {AdminError{Kind::kBadRequest, "body must be {\"name\": PHASE}"}, nullptr};
  if (status == "open" && load_agent_) {
    std::optional<store::PhaseRow> phase;
    Status found = store_.Run([&](store::Database& db) -> Status {
      auto p = store::FindPhase(db, name);
      if (!p.ok()) return p.status();
      phase = std::move(*p);
      return Status::Ok();
    });
    if (!found.ok()) return {FromStatus(found), nullptr};
    if (phase && phase->shape != "init")
      for (const store::AgentCondition& c : phase->conditions)
        if (Status loads = load_agent_(c.snapshot); !loads.ok())
          return {AdminError{Kind::kConflict, "condition '" + c.name + "': agent snapshot " + c.snapshot +
                                                  " cannot be served: " + loads.message() + "; the phase stays " +
                                                  phase->status},
                  nullptr};
  }
  Status s = store_.Run([&](store::Database& db) { return store::SetPhaseStatus(db, name, status); });
  if (!s.ok()) return {FromStatus(s), nullptr};
  return {std::nullopt, json({{"name", name}, {"status", status}})};
}

AdminResult AdminApi::Verify(const http::HttpRequest& req) const {
  auto a = req.query.find("assignment_id");
  auto c = req.query.find("code");
  if (a == req.query.end() || c == req.query.end())
    return {AdminError{Kind::kBadRequest, "needs ?assignment_id=...&code=..."}, nullptr};
  std::optional<store::AssignmentRow> row;
  WorkReport work;
  Status s = store_.Run([&](store::Database& db) -> Status {
    auto found = store::FindAssignment(db, a->second);
    if (!found.ok()) return found.status();
    row = *found;
    if (!row) return Status::Ok();
    auto dialogs = store::LoadDialogs(db, row->id);
    if (!dialogs.ok()) return dialogs.status();
    auto turns = LoadAllTurns(db, *dialogs);
    if (!turns.ok()) return turns.status();
    work = CheckWork(rule_, *dialogs, *turns);
    return Status::Ok();
  });
  if (!s.ok()) return {FromStatus(s), nullptr};
  if (!row) return {std::nullopt, json({{"valid", false}, {"reason", "unknown assignment"}})};
  bool valid = VerifyCompletionCode(secret_, row->assignment_id, row->worker_id, row->hit_id, c->second);
  // Per task: worker turns, on-task turns, the action performed and whether it
  // was the task shown, so that a reviewer sees what the code stands for.
  return {std::nullopt, json({{"valid", valid},
                              {"submitted", row->stage == "submitted"},
                              {"worker_id", row->worker_id},
                              {"code_issued", !row->completion_code.empty()},
                              {"work", work.ToJson(rule_)}})};
}

}  // namespace gda::hit
