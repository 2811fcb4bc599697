// The researchers' HTTP API under /admin/api/, behind a bearer token
// (Authorization: Bearer <token>): list phases with their progress, create,
// open and close phases, verify a completion code (and report per task what
// the worker did). With no token configured
// every call is refused. Handlers run on I/O threads and wait for the store
// (admin calls are rare). Thread-safe.
#ifndef GDA_SERVER_HIT_ADMIN_API_H_
#define GDA_SERVER_HIT_ADMIN_API_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "server/hit/address_rate_limiter.h"
#include "server/hit/work_check.h"
#include "server/http/http_server.h"
#include "server/store/store.h"

namespace gda::hit {

// What an admin handler answers: a JSON body and its status, or an error
// whose kind alone decides the HTTP status (AdminApi::Respond, the one place).
struct AdminError {
  enum class Kind { kBadRequest, kUnauthorized, kForbidden, kNotFound, kConflict, kTooManyRequests, kInternal };
  Kind kind;
  std::string message;
};
struct AdminResult {
  std::optional<AdminError> error;
  nlohmann::json body;
  int status = 200;  // of a success: 200, or 201 for a created phase
};

class AdminApi {
 public:
  // Loads the agent a snapshot id names (for the first worker), or says why it cannot.
  using AgentLoader = std::function<Status(const std::string& snapshot_id)>;
  // `rule` is what verify reports each task against (the service's rule);
  // `load_agent`, when set, is asked for every condition of a phase before it
  // opens: a phase whose agent cannot load is refused (409), not opened to workers.
  AdminApi(store::Store& store, std::string token, std::string secret, WorkRule rule, AgentLoader load_agent = {});
  // GET/POST /admin/api/phases, POST /admin/api/phases/open|close and GET
  // /admin/api/verify, each behind the token check: what Register installs,
  // and what the tests call without a socket.
  struct Route {
    std::string method, path;
    http::HttpHandler handler;
  };
  std::vector<Route> Routes();
  void Register(http::HttpServer& server);
  // nullopt when `req` carries the token; otherwise the 401/403 to send, or
  // 429 once its address made 10 wrong attempts (then one per 6 s): guessing
  // runs at 10 a minute, not thousands a second.
  std::optional<http::HttpResponse> Authorize(const http::HttpRequest& req);

  // The one mapping to HTTP: a result's body, or its error's kind as a status
  // (400, 401 + WWW-Authenticate, 403, 404, 409, 429 + Retry-After, 500).
  static http::HttpResponse Respond(const AdminResult& result);
  // A failed store Status as an error: NotFound 404, InvalidArgument 400,
  // anything else a logged 500 whose text stays in the log.
  static AdminError FromStatus(const Status& status);

 private:
  std::optional<AdminError> Check(const http::HttpRequest& req);
  AdminResult ListPhases() const;
  AdminResult CreatePhase(const http::HttpRequest& req) const;
  AdminResult SetStatus(const http::HttpRequest& req, const std::string& status) const;
  AdminResult Verify(const http::HttpRequest& req) const;

  store::Store& store_;
  std::string token_, secret_;
  WorkRule rule_;
  AgentLoader load_agent_;
  AddressRateLimiter wrong_tokens_{1.0 / 6, 10};  // wrong attempts per address
};

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_ADMIN_API_H_
