// The one table of errors a client can be sent: each ClientErrorCode has its
// wire code, whether it is fatal (the socket closes after it), the label it
// counts under in gda_errors_total, and the text the page shows the worker.
// Handlers return a ClientError (a code and, for the log and for developers,
// a detail); StatusToClientError is the one mapping from a Status. Constant
// data and pure functions: thread-safe.
#ifndef GDA_SERVER_HIT_CLIENT_ERROR_H_
#define GDA_SERVER_HIT_CLIENT_ERROR_H_

#include <optional>
#include <string>

#include "agent/util/status.h"

namespace gda::hit {

enum class ClientErrorCode {
  kMalformedJson, kBadMessage, kUnknownType, kOutOfOrder, kBadInput, kBadSurvey, kTooLarge, kRateLimited,
  kInvalidUtf8, kAgentNotReady, kAgentFailed, kStoreFailed, kInternal, kBadHello, kPreview, kClosed,
  kNoPhase, kWrongWorker, kPilotDisabled, kPilotRateLimited, kTakenOver, kHelloFailed,
};

struct ClientErrorSpec {
  ClientErrorCode code;
  const char* wire;         // "malformed_json": the "code" field
  bool fatal;               // the server closes the socket after it
  const char* metric;       // gda_errors_total{code="<metric>"}
  const char* page_text;    // what the worker is shown
};

// Every entry, in ClientErrorCode order.
const ClientErrorSpec& Spec(ClientErrorCode code);
// The entry whose wire code is `wire` (e.g. a transport rejection), if any.
std::optional<ClientErrorCode> FromWire(const std::string& wire);

struct ClientError {
  ClientErrorCode code;
  std::string detail;  // what was wrong, in words; never SQLite or exception text
};

// What a handler returns: nullopt when it answered, else the error to send.
using HandlerResult = std::optional<ClientError>;

// Where a failed Status came from; it decides the code and what the client
// may be told (a store or agent failure's own text only goes to the log).
enum class StatusSource { kStore, kAgent, kInput };
ClientError StatusToClientError(const Status& status, StatusSource source);

// {"type":"error","code","message":detail (or the page text),"fatal","text":page text}.
std::string ErrorJson(const ClientError& error);

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_CLIENT_ERROR_H_
