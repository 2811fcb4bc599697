#include "server/hit/completion_code.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "agent/util/crypto.h"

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

namespace {

// Writes `text` to `path` so that it appears whole or not at all.
Status WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return Status::IoError(tmp + ": " + std::strerror(errno));
  bool ok = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && fsync(fd) == 0;
  const int err = errno;
  close(fd);
  if (!ok || rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(ok ? errno : err);
    unlink(tmp.c_str());
    return Status::IoError(path + ": cannot write the completion-code secret: " + why);
  }
  const std::string dir = std::filesystem::path(path).parent_path().string();
  int dfd = open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    fsync(dfd);  // the rename itself survives a power loss
    close(dfd);
  }
  return Status::Ok();
}

}  // namespace

Result<std::string> LoadOrCreateSecret(const std::string& path, int64_t codes_issued) {
  std::ifstream in(path);
  if (in) {
    std::stringstream ss;
    ss << in.rdbuf();
    std::string s = ss.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    if (s.empty())
      return Status::InvalidArgument(
          path + " is empty. " +
          (codes_issued == 0 ? std::string("No completion code was issued yet: delete it and start again to make a new one.")
                             : "The database holds " + std::to_string(codes_issued) +
                                   " completion code(s) made with the secret: restore the file from a backup (codes verify "
                                   "only with the secret that made them)."));
    if (s.size() < 16) return Status::InvalidArgument(path + ": secret is shorter than 16 characters");
    return s;
  }
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return Status::IoError(path + ": cannot read the completion-code secret");
  if (codes_issued > 0)
    return Status::InvalidArgument(path + " is missing but the database holds " + std::to_string(codes_issued) +
                                   " completion code(s) made with it: restore the file from a backup; a new secret "
                                   "would make every code already given out fail to verify, so none is made");
  auto raw = RandomBytes(32);
  if (!raw.ok()) return raw.status();
  std::string secret = ToHex(*raw);
  GDA_RETURN_IF_ERROR(WriteFileAtomically(path, secret + "\n"));
  return secret;
}

}  // namespace gda::hit
