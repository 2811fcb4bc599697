#include "server/hit/admin_api.h"

#include <nlohmann/json.hpp>

#include "server/hit/completion_code.h"
#include "server/hit/sha256.h"
#include "server/store/hit_tables.h"
#include "server/store/phase_tables.h"

namespace gda::hit {

using nlohmann::json;

namespace {

http::HttpResponse JsonError(int status, const std::string& message) {
  return http::HttpResponse::Json(json({{"error", message}}).dump() + "\n", status);
}

}  // namespace

AdminApi::AdminApi(store::StoreWriter& store, std::string token, std::string secret, WorkRule rule)
    : store_(store), token_(std::move(token)), secret_(std::move(secret)), rule_(rule) {}

void AdminApi::Register(http::HttpServer& server) {
  auto guard = [this](auto body) {
    return [this, body](const http::HttpRequest& req) {
      if (auto refused = Authorize(req)) return *refused;
      return body(req);
    };
  };
  server.Route("GET", "/admin/api/phases", guard([this](const http::HttpRequest&) { return ListPhases(); }));
  server.Route("POST", "/admin/api/phases", guard([this](const http::HttpRequest& r) { return CreatePhase(r); }));
  server.Route("POST", "/admin/api/phases/open", guard([this](const http::HttpRequest& r) { return SetStatus(r, "open"); }));
  server.Route("POST", "/admin/api/phases/close", guard([this](const http::HttpRequest& r) { return SetStatus(r, "closed"); }));
  server.Route("GET", "/admin/api/verify", guard([this](const http::HttpRequest& r) { return Verify(r); }));
}

std::optional<http::HttpResponse> AdminApi::Authorize(const http::HttpRequest& req) {
  if (token_.empty()) return JsonError(403, "the admin API is off: start gda serve with --admin-token (or GDA_ADMIN_TOKEN)");
  auto remote = req.headers.find("x-gda-remote");
  const std::string address = remote == req.headers.end() ? "" : remote->second;
  // Checked before the token, so that a blocked address learns nothing.
  if (wrong_tokens_.Blocked(address)) {
    http::HttpResponse res = JsonError(429, "too many wrong admin tokens from your address; wait a minute");
    res.headers["Retry-After"] = "60";
    return res;
  }
  auto it = req.headers.find("authorization");
  const std::string expected = "Bearer " + token_;
  if (it == req.headers.end() || !ConstantTimeEquals(it->second, expected)) {
    wrong_tokens_.Allow(address);
    http::HttpResponse res = JsonError(401, "missing or wrong bearer token");
    res.headers["WWW-Authenticate"] = "Bearer";
    return res;
  }
  return std::nullopt;
}

http::HttpResponse AdminApi::ListPhases() const {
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
  if (!s.ok()) return JsonError(500, s.message());
  return http::HttpResponse::Json(out.dump(2) + "\n");
}

http::HttpResponse AdminApi::CreatePhase(const http::HttpRequest& req) const {
  json body = json::parse(req.body, nullptr, false);
  if (body.is_discarded()) return JsonError(400, "body is not JSON");
  auto phase = store::PhaseFromJson(body);
  if (!phase.ok()) return JsonError(400, phase.status().message());
  Status s = store_.Run([&](store::Database& db) { return store::InsertPhase(db, *phase); });
  if (!s.ok()) return JsonError(s.code() == StatusCode::kInvalidArgument ? 409 : 500, s.message());
  return http::HttpResponse::Json(phase->ToJson().dump() + "\n", 201);
}

http::HttpResponse AdminApi::SetStatus(const http::HttpRequest& req, const std::string& status) const {
  json body = json::parse(req.body, nullptr, false);
  std::string name = body.is_object() ? body.value("name", "") : "";
  if (name.empty()) return JsonError(400, "body must be {\"name\": PHASE}");
  Status s = store_.Run([&](store::Database& db) { return store::SetPhaseStatus(db, name, status); });
  if (!s.ok()) return JsonError(s.code() == StatusCode::kNotFound ? 404 : 400, s.message());
  return http::HttpResponse::Json(json({{"name", name}, {"status", status}}).dump() + "\n");
}

http::HttpResponse AdminApi::Verify(const http::HttpRequest& req) const {
  auto a = req.query.find("assignment_id");
  auto c = req.query.find("code");
  if (a == req.query.end() || c == req.query.end()) return JsonError(400, "needs ?assignment_id=...&code=...");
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
  if (!s.ok()) return JsonError(500, s.message());
  if (!row) return http::HttpResponse::Json(json({{"valid", false}, {"reason", "unknown assignment"}}).dump() + "\n");
  bool valid = VerifyCompletionCode(secret_, row->assignment_id, row->worker_id, row->hit_id, c->second);
  // Per task: worker turns, on-task turns, the action performed and whether it
  // was the task shown, so that a reviewer sees what the code stands for.
  return http::HttpResponse::Json(json({{"valid", valid},
                                        {"submitted", row->stage == "submitted"},
                                        {"worker_id", row->worker_id},
                                        {"code_issued", !row->completion_code.empty()},
                                        {"work", work.ToJson(rule_)}})
                                      .dump() +
                                  "\n");
}

}  // namespace gda::hit
