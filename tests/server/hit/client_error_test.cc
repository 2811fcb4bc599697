// The error table: one entry per code with a unique wire code, the fatal
// ones as the protocol documents, and Status mapped so that a store's text
// never reaches the worker.
#include "server/hit/client_error.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

namespace gda::hit {
namespace {

TEST(ClientError, OneEntryPerCodeWithUniqueWireCodes) {
  std::set<std::string> wires;
  for (int i = 0; i <= static_cast<int>(ClientErrorCode::kHelloFailed); ++i) {
    const ClientErrorSpec& s = Spec(static_cast<ClientErrorCode>(i));
    EXPECT_EQ(static_cast<int>(s.code), i);
    EXPECT_TRUE(wires.insert(s.wire).second) << s.wire;
    EXPECT_FALSE(std::string(s.page_text).empty()) << s.wire;
    EXPECT_EQ(FromWire(s.wire), s.code);
  }
  EXPECT_FALSE(FromWire("dance").has_value());
  EXPECT_TRUE(Spec(ClientErrorCode::kBadHello).fatal);
  EXPECT_TRUE(Spec(ClientErrorCode::kTakenOver).fatal);
  EXPECT_FALSE(Spec(ClientErrorCode::kOutOfOrder).fatal);
  EXPECT_FALSE(Spec(ClientErrorCode::kInternal).fatal);
}

TEST(ClientError, StoreTextNeverReachesTheWorker) {
  const Status sqlite = Status::IoError("sqlite: database disk image is malformed");
  ClientError e = StatusToClientError(sqlite, StatusSource::kStore);
  EXPECT_EQ(e.code, ClientErrorCode::kStoreFailed);
  const std::string wire = ErrorJson(e);
  EXPECT_EQ(wire.find("sqlite"), std::string::npos) << wire;
  auto j = nlohmann::json::parse(wire);
  EXPECT_EQ(j["code"], "store_failed");
  EXPECT_EQ(j["fatal"], false);
  EXPECT_EQ(j["text"], Spec(ClientErrorCode::kStoreFailed).page_text);
  EXPECT_EQ(StatusToClientError(Status::Corruption("bad state json"), StatusSource::kAgent).code,
            ClientErrorCode::kAgentFailed);
  EXPECT_EQ(ErrorJson(StatusToClientError(Status::Corruption("bad state json"), StatusSource::kAgent)).find("json"),
            std::string::npos);
}

TEST(ClientError, AnAgentRefusingAnInputSaysWhy) {
  ClientError e = StatusToClientError(Status::InvalidArgument("I asked a yes/no question"), StatusSource::kAgent);
  EXPECT_EQ(e.code, ClientErrorCode::kBadInput);
  EXPECT_EQ(nlohmann::json::parse(ErrorJson(e))["message"], "I asked a yes/no question");
  EXPECT_EQ(StatusToClientError(Status::Unsupported("agent not ready"), StatusSource::kAgent).code,
            ClientErrorCode::kAgentNotReady);
}

}  // namespace
}  // namespace gda::hit
