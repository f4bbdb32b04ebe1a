// The server's insides, shared by server.cpp (listener, HTTP) and ws_session.cpp.
#pragma once

#include <utility>  // before Boost 1.74's asio/awaitable.hpp, which uses std::exchange without it

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <map>
#include <optional>
#include <thread>
#include <vector>

#include "pneuma/base/listeners.hpp"
#include "pneuma/live/server.hpp"

namespace pneuma::live {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

class WsSession;

/// One open connection in the server's count, from accept to close (an HTTP session's, then
/// its WebSocket's).
class ConnectionSlot {
 public:
  explicit ConnectionSlot(std::atomic<int>& open) : open_(open) { ++open_; }
  ~ConnectionSlot() { --open_; }
  ConnectionSlot(const ConnectionSlot&) = delete;
  ConnectionSlot& operator=(const ConnectionSlot&) = delete;

 private:
  std::atomic<int>& open_;
};

struct Server::Impl {
  Impl(Hub& h, ServerOptions o);
  Hub& hub;
  ServerOptions opts;
  std::string token;
  struct File {
    std::string body, mime;
  };
  std::map<std::string, File> files;  // by request path; nothing else is served
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  net::steady_timer frame_timer{ioc};
  net::steady_timer accept_timer{ioc};  // the pause after accept() failed at the descriptor limit
  int budget = 0;                       // connection_budget(Server::kMaxConnections)
  std::atomic<int> open{0};             // connections now (changed on the server's thread)
  ListenerCounts counts;
  std::thread thread;
  std::vector<std::weak_ptr<WsSession>> sessions;
  Json events = Json::array();  // every event so far (polled from the hub)
  std::size_t events_next = 0;
  std::uint64_t frame_no = 0;
  std::atomic<std::uint64_t> frames_sent{0}, frames_dropped{0}, refused{0}, clients{0};
  std::atomic<bool> control_busy{false};
  std::thread control_worker;
  unsigned short port = 0;

  void accept();
  void on_frame();
  struct Reply {
    http::status status = http::status::ok;
    std::string body;
    std::string mime = "text/plain; charset=utf-8";
    bool upgrade = false;  ///< to the WebSocket at /ws (the session makes it)
  };
  /// What a request read whole is answered (no I/O): a file, a refusal (counted), or the
  /// upgrade.
  Reply reply_to(const http::request<http::string_body>& req);
  /// What a request the parser could not read (`ec`) is answered: 431, 413 or 400; none
  /// when the client went away or was too slow.
  static std::optional<Reply> reply_to_unreadable(beast::error_code ec);
  /// "" when the request may go on, else why not (with the status to answer).
  http::status check(const http::request<http::string_body>& req, bool websocket, std::string& why) const;
  /// The Host values this server answers to.
  std::vector<std::string> hosts() const;
  /// Sends a set or swap request to the control socket off this thread; the answer comes
  /// back to `s` on this thread.
  void control(std::shared_ptr<WsSession> s, Json id, Json request);
};

/// A browser's message over the WebSocket, read and checked (no I/O): what its session does.
struct WsMessage {
  enum class Kind { subscribe, control, error } kind = Kind::error;
  std::vector<int> cols;           ///< subscribe: the hub's columns, in the order asked
  std::vector<std::string> names;  ///< subscribe: their names
  Json sub;                        ///< subscribe: the page's number for it
  Json id, request;                ///< control: the page's id; set or swap with only the control socket's keys
  std::string error;               ///< error: why (answered {"type": "error", "error"})
};
WsMessage parse_ws_message(const std::string& text, const std::vector<std::string>& columns);

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(Server::Impl& srv, tcp::socket&& sock, std::unique_ptr<ConnectionSlot> slot)
      : srv_(srv), ws_(std::move(sock)), slot_(std::move(slot)) {}
  void run(http::request<http::string_body> req);
  /// Builds and queues this client's frame (new rows, new events, timing); on the server's thread.
  void frame(bool with_timing);
  /// Queues a message; a frame is dropped (false, counted) when the client is kMaxQueued
  /// frames behind; a `must` message (the first, an answer, an error) never is.
  bool send(std::shared_ptr<const std::string> text, bool must = false);
  /// The control socket's answer to this client's set or swap: queued, and the client's
  /// next message read.
  void answered(std::shared_ptr<const std::string> text);

 private:
  void read();
  /// Reads the next message unless an answer is awaited or kMaxQueued answers wait to be sent
  /// (then the client waits, in TCP, and nothing it sends is lost or unanswered).
  void read_more();
  void on_message(const std::string& text);
  void write_next();
  Server::Impl& srv_;
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer in_;
  std::unique_ptr<ConnectionSlot> slot_;
  struct Out {
    std::shared_ptr<const std::string> text;
    bool must;
  };
  std::deque<Out> out_;
  std::size_t musts_ = 0;  // `must` messages in out_
  bool writing_ = false, open_ = false, awaiting_ = false, reading_ = false;
  std::vector<int> cols_;
  std::vector<std::string> names_;
  Json subscription_;  // the page's number for its current subscription
  std::uint64_t row_next_ = 0;
  std::size_t event_next_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace pneuma::live
