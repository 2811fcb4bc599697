#include "server/hit/client_error.h"

#include <nlohmann/json.hpp>

namespace gda::hit {

namespace {

using C = ClientErrorCode;

// The table. Metric labels are the wire codes, so dashboards keyed on them stay.
constexpr ClientErrorSpec kSpecs[] = {
    {C::kMalformedJson, "malformed_json", false, "malformed_json", "The page sent a message the server could not read."},
    {C::kBadMessage, "bad_message", false, "bad_message", "The page sent a message the server could not read."},
    {C::kUnknownType, "unknown_type", false, "unknown_type", "The page sent a message the server does not know."},
    {C::kOutOfOrder, "out_of_order", false, "out_of_order", "That came out of turn; please wait for the robot's reply."},
    {C::kBadInput, "bad_input", false, "bad_input", "The robot could not take that answer; please answer its question."},
    {C::kBadSurvey, "bad_survey", false, "bad_survey", "Please answer every survey question (1 to 7)."},
    {C::kTooLarge, "too_large", false, "too_large", "That message is too long."},
    {C::kRateLimited, "rate_limited", false, "rate_limited", "Too many messages at once; please slow down."},
    {C::kInvalidUtf8, "invalid_utf8", false, "invalid_utf8", "The page sent text the server could not read."},
    {C::kAgentNotReady, "agent_not_ready", false, "agent_not_ready", "The robot is not ready yet; please come back later."},
    {C::kAgentFailed, "agent_failed", false, "agent_failed", "The robot had a problem; please try again."},
    {C::kStoreFailed, "store_failed", false, "store_failed", "Your last message could not be saved; please send it again."},
    {C::kInternal, "internal", false, "internal", "The server could not handle this message; please try again."},
    {C::kBadHello, "bad_hello", true, "bad_hello", "This HIT link is incomplete; please open it again from MTurk."},
    {C::kPreview, "preview", true, "preview", "This is a preview; accept the HIT to start."},
    {C::kClosed, "closed", true, "closed", "This study is not taking new workers right now. Please return the HIT."},
    {C::kNoPhase, "no_phase", true, "no_phase", "This HIT link does not say which study it belongs to."},
    {C::kWrongWorker, "wrong_worker", true, "wrong_worker", "This HIT belongs to another worker."},
    {C::kPilotDisabled, "pilot_disabled", true, "pilot_disabled", "This server only runs MTurk assignments."},
    {C::kPilotRateLimited, "pilot_rate_limited", true, "pilot_rate_limited", "Too many new pilot HITs from your address; try again later."},
    {C::kTakenOver, "taken_over", true, "taken_over", "This HIT continues in another tab or window."},
    {C::kHelloFailed, "hello_failed", true, "hello_failed", "The server could not open your HIT; please reload the page in a minute."},
};
static_assert(sizeof(kSpecs) / sizeof(kSpecs[0]) == static_cast<size_t>(C::kHelloFailed) + 1,
              "one table entry per ClientErrorCode");

}  // namespace

const ClientErrorSpec& Spec(ClientErrorCode code) { return kSpecs[static_cast<size_t>(code)]; }

std::optional<ClientErrorCode> FromWire(const std::string& wire) {
  for (const ClientErrorSpec& s : kSpecs)
    if (wire == s.wire) return s.code;
  return std::nullopt;
}

ClientError StatusToClientError(const Status& status, StatusSource source) {
  switch (source) {
    case StatusSource::kInput:
      return {C::kBadInput, status.message()};
    case StatusSource::kAgent:
      // The agent refusing an input says why in words meant for the worker.
      if (status.code() == StatusCode::kInvalidArgument) return {C::kBadInput, status.message()};
      if (status.code() == StatusCode::kUnsupported) return {C::kAgentNotReady, ""};
      return {C::kAgentFailed, ""};
    case StatusSource::kStore:
      break;
  }
  return {C::kStoreFailed, ""};
}

std::string ErrorJson(const ClientError& error) {
  const ClientErrorSpec& spec = Spec(error.code);
  nlohmann::json j = {{"type", "error"},
                      {"code", spec.wire},
                      {"message", error.detail.empty() ? std::string(spec.page_text) : error.detail},
                      {"fatal", spec.fatal},
                      {"text", spec.page_text}};
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace gda::hit
