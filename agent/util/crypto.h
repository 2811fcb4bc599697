// Cryptography from OpenSSL's libcrypto, the one hash for everything: SHA-256
// (agent snapshots' content ids), HMAC-SHA256 (the HIT's completion codes), a
// constant-time compare (admin tokens, codes) and random bytes from the
// system's CSPRNG (the code secret). Thread-safe.
#ifndef GDA_AGENT_UTIL_CRYPTO_H_
#define GDA_AGENT_UTIL_CRYPTO_H_

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "agent/util/status.h"

namespace gda {

using Digest = std::array<uint8_t, 32>;

Digest Sha256(std::string_view data);
// SHA-256 fed piece by piece (a snapshot's files, one after another).
class Sha256Stream {
 public:
  Sha256Stream();
  ~Sha256Stream();
  Sha256Stream(const Sha256Stream&) = delete;
  Sha256Stream& operator=(const Sha256Stream&) = delete;
  void Update(std::string_view data);
  // The digest of everything given so far; the stream is spent afterwards.
  Digest Finish();

 private:
  void* ctx_;  // EVP_MD_CTX, kept out of this header
};
Digest HmacSha256(std::string_view key, std::string_view message);
std::string ToHex(const Digest& d);
std::string ToHex(std::string_view bytes);
// Compares in time independent of where the strings differ.
bool ConstantTimeEquals(std::string_view a, std::string_view b);
// `n` bytes from RAND_bytes; IoError when the generator cannot be seeded.
Result<std::string> RandomBytes(size_t n);

}  // namespace gda

#endif  // GDA_AGENT_UTIL_CRYPTO_H_
