#include "server/hit/completion_code.h"

#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "server/hit/sha256.h"

namespace gda::hit {

std::string CompletionCode(const std::string& secret, const std::string& assignment_id, const std::string& worker_id,
                           const std::string& hit_id) {
  Digest d = HmacSha256(secret, "gda-completion-v1|" + assignment_id + "|" + worker_id + "|" + hit_id);
  return "GDA-" + ToHex(d).substr(0, 20);
}

bool VerifyCompletionCode(const std::string& secret, const std::string& assignment_id, const std::string& worker_id,
                          const std::string& hit_id, const std::string& code) {
  return ConstantTimeEquals(CompletionCode(secret, assignment_id, worker_id, hit_id), code);
}

Result<std::string> LoadOrCreateSecret(const std::string& path) {
  std::ifstream in(path);
  if (in) {
    std::stringstream ss;
    ss << in.rdbuf();
    std::string s = ss.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    if (s.size() < 16) return Status::InvalidArgument(path + ": secret is shorter than 16 characters");
    return s;
  }
  std::ifstream urandom("/dev/urandom", std::ios::binary);
  char raw[32];
  if (!urandom.read(raw, sizeof raw)) return Status::IoError("cannot read /dev/urandom for a new secret");
  Digest d{};
  for (int i = 0; i < 32; ++i) d[i] = static_cast<uint8_t>(raw[i]);
  std::string secret = ToHex(d);
  {
    std::ofstream out(path, std::ios::trunc);
    if (!(out << secret << "\n")) return Status::IoError(path + ": cannot write the completion-code secret");
  }
  chmod(path.c_str(), 0600);
  return secret;
}

}  // namespace gda::hit
