// Plain request and response values that route handlers see, so that code
// outside server/http never includes Beast.
#ifndef GDA_SERVER_HTTP_HTTP_TYPES_H_
#define GDA_SERVER_HTTP_HTTP_TYPES_H_

#include <functional>
#include <map>
#include <string>

namespace gda::http {

struct HttpRequest {
  std::string method;  // "GET"
  std::string path;    // decoded path without the query, e.g. "/healthz"
  std::map<std::string, std::string> query;
  std::map<std::string, std::string> headers;  // lower-case names
  std::string body;
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
  std::map<std::string, std::string> headers;

  static HttpResponse Json(const std::string& body, int status = 200) {
    return {status, "application/json", body, {}};
  }
  static HttpResponse Text(const std::string& body, int status = 200) {
    return {status, "text/plain; charset=utf-8", body, {}};
  }
};

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

}  // namespace gda::http

#endif  // GDA_SERVER_HTTP_HTTP_TYPES_H_
