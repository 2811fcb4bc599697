// The HIT service's cryptography, all from OpenSSL's libcrypto: SHA-256,
// HMAC-SHA256 (the completion code), a constant-time compare (tokens, codes)
// and random bytes from the system's CSPRNG (the secret). Thread-safe.
#ifndef GDA_SERVER_HIT_CRYPTO_H_
#define GDA_SERVER_HIT_CRYPTO_H_

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "agent/util/status.h"

namespace gda::hit {

using Digest = std::array<uint8_t, 32>;

Digest Sha256(std::string_view data);
Digest HmacSha256(std::string_view key, std::string_view message);
std::string ToHex(const Digest& d);
std::string ToHex(std::string_view bytes);
// Compares in time independent of where the strings differ.
bool ConstantTimeEquals(std::string_view a, std::string_view b);
// `n` bytes from RAND_bytes; IoError when the generator cannot be seeded.
Result<std::string> RandomBytes(size_t n);

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_CRYPTO_H_
