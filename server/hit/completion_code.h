// The completion code a worker pastes back: "GDA-" and 20 hex digits of
// HMAC-SHA256(secret, "gda-completion-v1|" assignmentId "|" workerId "|" hitId).
// Researchers verify it later with the same secret; a worker cannot forge one
// for another assignment. Also loads (or creates) the secret file.
#ifndef GDA_SERVER_HIT_COMPLETION_CODE_H_
#define GDA_SERVER_HIT_COMPLETION_CODE_H_

#include <string>

#include "agent/util/status.h"

namespace gda::hit {

std::string CompletionCode(const std::string& secret, const std::string& assignment_id, const std::string& worker_id,
                           const std::string& hit_id);
bool VerifyCompletionCode(const std::string& secret, const std::string& assignment_id, const std::string& worker_id,
                          const std::string& hit_id, const std::string& code);

// Reads the secret at `path`. A missing file is created (32 random bytes from
// RAND_bytes, hex, mode 0600: temp file, fsync, rename, fsync of the folder,
// so a kill leaves no file or a whole one) only when `codes_issued` is 0;
// otherwise codes made with the lost secret would stop verifying, so it is an
// error that says so. An empty or short file is an error that says what to do.
Result<std::string> LoadOrCreateSecret(const std::string& path, int64_t codes_issued);

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_COMPLETION_CODE_H_
