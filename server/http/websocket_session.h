// Private to server/http: hands an upgraded HTTP request over from
// http_server.cc to websocket_session.cc, the only two Beast translation units.
// Nothing outside this folder includes it.
#ifndef GDA_SERVER_HTTP_WEBSOCKET_SESSION_H_
#define GDA_SERVER_HTTP_WEBSOCKET_SESSION_H_

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <memory>

#include "server/http/connection_limits.h"
#include "server/http/websocket.h"

namespace gda::http {

// Accepts the upgrade on `stream` and runs the session until it closes; it
// keeps itself alive through its pending operations and holds `ticket` (its
// place under the connection caps) until then. Bytes of messages still
// arriving are taken from `budget`, which must outlive the session.
void StartWebSocketSession(boost::beast::tcp_stream stream,
                           boost::beast::http::request<boost::beast::http::string_body> upgrade, HttpRequest plain,
                           std::shared_ptr<WebSocketHandler> handler, const WebSocketOptions& options,
                           std::shared_ptr<ConnectionTicket> ticket, MessageBudget* budget);

}  // namespace gda::http

#endif  // GDA_SERVER_HTTP_WEBSOCKET_SESSION_H_
