#include "server/http/static_files.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "agent/util/strings.h"

namespace gda::http {

namespace fs = std::filesystem;

StaticFiles::StaticFiles(std::string prefix, std::string root) : prefix_(std::move(prefix)) {
  std::error_code ec;
  root_ = fs::weakly_canonical(fs::path(root), ec).string();
}

std::string StaticFiles::ContentType(const std::string& ext) {
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".js") return "text/javascript; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".xml") return "application/xml";
  if (ext == ".txt" || ext == ".md") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

std::optional<std::string> DecodePathSegment(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      out += s[i];
      continue;
    }
    if (i + 2 >= s.size() || !std::isxdigit(static_cast<unsigned char>(s[i + 1])) ||
        !std::isxdigit(static_cast<unsigned char>(s[i + 2])))
      return std::nullopt;
    char c = static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
    if (c == '\0' || c == '/' || c == '\\') return std::nullopt;
    out += c;
    i += 2;
  }
  return out;
}

std::optional<HttpResponse> StaticFiles::Serve(const std::string& path, const std::string& if_none_match) const {
  if (!StartsWith(path, prefix_)) return std::nullopt;
  HttpResponse not_found = HttpResponse::Text("not found\n", 404);
  fs::path file(root_);
  for (const std::string& raw : Split(path.substr(prefix_.size()), '/')) {
    auto segment = DecodePathSegment(raw);
    if (!segment) return not_found;
    if (segment->empty() || *segment == ".") continue;
    if (*segment == ".." || (*segment)[0] == '.') return not_found;  // no parent, no hidden files
    file /= *segment;
  }
  std::error_code ec;
  if (fs::is_directory(file, ec)) file /= "index.html";
  fs::path real = fs::canonical(file, ec);
  if (ec || !fs::is_regular_file(real, ec)) return not_found;
  // A symlink must not lead out of the root.
  std::string real_s = real.string();
  if (real_s != root_ && !StartsWith(real_s, root_ + "/")) return not_found;

  auto size = fs::file_size(real, ec);
  auto mtime = fs::last_write_time(real, ec).time_since_epoch().count();
  std::string etag = "\"" + std::to_string(size) + "-" + std::to_string(mtime) + "\"";
  HttpResponse r;
  r.headers["ETag"] = etag;
  r.headers["Cache-Control"] = "public, max-age=300";
  if (!if_none_match.empty() && if_none_match == etag) {
    r.status = 304;
    r.content_type.clear();
    return r;
  }
  std::ifstream in(real, std::ios::binary);
  std::stringstream body;
  body << in.rdbuf();
  r.body = body.str();
  r.content_type = ContentType(real.extension().string());
  return r;
}

}  // namespace gda::http
