// Completion codes: "GDA-" and 20 hex digits of HMAC-SHA256, bound to the
// assignment, worker and HIT they were issued for and to the secret.
#include "server/hit/completion_code.h"

#include <gtest/gtest.h>

namespace gda::hit {
namespace {

TEST(CompletionCode, VerifiesOnlyItsAssignment) {
  std::string code = CompletionCode("secret-secret-secret", "A1", "W1", "H1");
  EXPECT_EQ(code.rfind("GDA-", 0), 0u);
  EXPECT_EQ(code.size(), 24u);
  EXPECT_TRUE(VerifyCompletionCode("secret-secret-secret", "A1", "W1", "H1", code));
  EXPECT_FALSE(VerifyCompletionCode("secret-secret-secret", "A2", "W1", "H1", code));
  EXPECT_FALSE(VerifyCompletionCode("another-secret-here", "A1", "W1", "H1", code));
}

}  // namespace
}  // namespace gda::hit
