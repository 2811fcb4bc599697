// The researchers' HTTP API under /admin/api/, behind a bearer token
// (Authorization: Bearer <token>): list phases with their progress, create,
// open and close phases, verify a completion code (and report per task what
// the worker did). With no token configured
// every call is refused. Handlers run on I/O threads and wait for the store
// (admin calls are rare). Thread-safe.
#ifndef GDA_SERVER_HIT_ADMIN_API_H_
#define GDA_SERVER_HIT_ADMIN_API_H_

#include <string>

#include "server/hit/address_rate_limiter.h"
#include "server/hit/work_check.h"
#include "server/http/http_server.h"
#include "server/store/store_writer.h"

namespace gda::hit {

class AdminApi {
 public:
  // `rule` is what verify reports each task against (the service's rule).
  AdminApi(store::StoreWriter& store, std::string token, std::string secret, WorkRule rule);
  // Registers GET/POST /admin/api/phases, POST /admin/api/phases/open|close, GET /admin/api/verify.
  void Register(http::HttpServer& server);
  // nullopt when `req` carries the token; otherwise the 401/403 to send, or
  // 429 once its address made 10 wrong attempts (then one per 6 s): guessing
  // runs at 10 a minute, not thousands a second.
  std::optional<http::HttpResponse> Authorize(const http::HttpRequest& req);

 private:
  http::HttpResponse ListPhases() const;
  http::HttpResponse CreatePhase(const http::HttpRequest& req) const;
  http::HttpResponse SetStatus(const http::HttpRequest& req, const std::string& status) const;
  http::HttpResponse Verify(const http::HttpRequest& req) const;

  store::StoreWriter& store_;
  std::string token_, secret_;
  WorkRule rule_;
  AddressRateLimiter wrong_tokens_{1.0 / 6, 10};  // wrong attempts per address
};

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_ADMIN_API_H_
