// StaticFiles maps URL paths onto files under a root folder, refusing anything
// that would resolve outside it (.., symlinks out, encoded slashes). Immutable
// after construction; safe to share between threads.
#ifndef GDA_SERVER_HTTP_STATIC_FILES_H_
#define GDA_SERVER_HTTP_STATIC_FILES_H_

#include <optional>
#include <string>

#include "server/http/http_types.h"

namespace gda::http {

class StaticFiles {
 public:
  // Serves `root` under the URL prefix `prefix` ("/" or "/maps/").
  StaticFiles(std::string prefix, std::string root);

  // The response for `path`, or nullopt when the prefix does not match.
  // Outside the root or missing: 404. `if_none_match` gives 304 on a matching ETag.
  std::optional<HttpResponse> Serve(const std::string& path, const std::string& if_none_match) const;

  static std::string ContentType(const std::string& extension);

 private:
  std::string prefix_;
  std::string root_;  // canonical
};

// Percent-decodes `s`; nullopt on a malformed escape or a decoded NUL or '/'.
std::optional<std::string> DecodePathSegment(const std::string& s);

}  // namespace gda::http

#endif  // GDA_SERVER_HTTP_STATIC_FILES_H_
