#include "server/http/websocket.h"

#include <nlohmann/json.hpp>

namespace gda::http {

std::string ErrorMessage(const std::string& code, const std::string& message, bool fatal) {
  nlohmann::json j = {{"type", "error"}, {"code", code}, {"message", message}, {"fatal", fatal}};
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

bool OriginAllowed(const std::string& origin, const std::string& host, const WebSocketOptions& options) {
  if (origin.empty()) return true;
  for (const std::string& allowed : options.allowed_origins)
    if (allowed == "*" || allowed == origin) return true;
  // Same host: "scheme://" + host must be the Host header (port included).
  const size_t scheme_end = origin.find("://");
  return scheme_end != std::string::npos && !host.empty() && origin.substr(scheme_end + 3) == host;
}

bool IsValidUtf8(std::string_view s) {
  size_t i = 0, n = s.size();
  while (i < n) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    int len;
    uint32_t cp;
    if ((c & 0xE0) == 0xC0) len = 2, cp = c & 0x1F;
    else if ((c & 0xF0) == 0xE0) len = 3, cp = c & 0x0F;
    else if ((c & 0xF8) == 0xF0) len = 4, cp = c & 0x07;
    else return false;
    if (i + len > n) return false;
    for (int k = 1; k < len; ++k) {
      unsigned char cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000)) return false;
    if (cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += len;
  }
  return true;
}

}  // namespace gda::http
