// SHA-256 (FIPS 180-4) and HMAC-SHA256 (RFC 2104), written here so that the
// completion code needs no crypto library; checked against the FIPS and
// RFC 4231 test vectors in tests/server/hit. Pure functions; thread-safe.
#ifndef GDA_SERVER_HIT_SHA256_H_
#define GDA_SERVER_HIT_SHA256_H_

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace gda::hit {

using Digest = std::array<uint8_t, 32>;

Digest Sha256(std::string_view data);
Digest HmacSha256(std::string_view key, std::string_view message);
std::string ToHex(const Digest& d);
// Compares in time independent of where the strings differ.
bool ConstantTimeEquals(std::string_view a, std::string_view b);

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_SHA256_H_
