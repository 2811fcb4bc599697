// The WebSocket to `gda serve` over Boost.Beast (the only Beast translation
// unit of the bridge). One read is always outstanding so server pings are
// answered whenever the link is being driven; messages queue until Receive.
// Not thread-safe: one thread drives it.
#ifndef GDA_SERVER_BRIDGE_WS_LINK_H_
#define GDA_SERVER_BRIDGE_WS_LINK_H_

#include <memory>
#include <string>

#include "server/bridge/links.h"

namespace gda::bridge {

class WsLink : public ServerLink {
 public:
  // `server` is "HOST:PORT" of gda serve (plain ws:// and http://; put TLS in a proxy).
  explicit WsLink(std::string server);
  ~WsLink() override;
  Status Connect() override;
  Status Send(const std::string& text) override;
  Result<std::string> Receive(Millis timeout) override;
  Result<std::string> FetchWorld() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Splits "HOST:PORT"; InvalidArgument when it is not that shape.
Status SplitHostPort(const std::string& server, std::string* host, std::string* port);

}  // namespace gda::bridge

#endif  // GDA_SERVER_BRIDGE_WS_LINK_H_
