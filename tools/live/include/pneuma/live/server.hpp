// The live page's server: HTTP for the page and its files, one WebSocket per browser for
// the data (Boost.Beast, header-only in Debian's libboost-dev), all on one thread of its
// own; the stepping thread never sees it. Every request and the WebSocket need the
// random token printed at start (401 without, 403 when wrong); the Host header must name
// the address listened on and an Origin, when sent (always by browsers on a WebSocket),
// must be that same origin (403 otherwise), so that neither another site nor a DNS
// rebinding can reach the run. Set and swap from the page go to the run's control socket
// (the `pneuma set`/`swap` path) only when the server was started with control allowed
// (`--live-control`).
//
// Bounded whatever a browser does: at most kMaxClients WebSockets, 64 KiB per message
// in, one frame per client per 1/60 s out with at most `rows_per_frame` rows of at most
// kMaxSignals signals, and at most kMaxQueued frames waiting per client: a client that
// reads slower loses frames, counted (stats().frames_dropped and on its page); answers to
// its sets and swaps are never dropped: the next message is read once the last answer is
// on its way. At most kMaxConnections connections at once (fewer when the descriptor limit
// is low: connection_budget), one more answered 503 and closed; a request header over
// kMaxHeader bytes is answered 431, a body over kMaxBody 413, a malformed request 400.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "pneuma/live/hub.hpp"

namespace pneuma::live {

struct ServerOptions {
  std::string address = "127.0.0.1";
  unsigned short port = 0;  ///< 0: a free port
  bool control = false;     ///< --live-control: the page may set and swap
  std::string control_socket;  ///< where set and swap go
  std::string www_dir;         ///< index.html, app.js, style.css
  std::string chart_js = "/usr/share/javascript/chart.js/chart.min.js";  ///< Debian's libjs-chart.js
  std::size_t rows_per_frame = 600;
};

struct ServerStats {
  std::uint64_t frames_sent = 0, frames_dropped = 0, refused = 0, clients = 0;
  std::uint64_t connections = 0;   ///< open now (HTTP and WebSocket)
  std::uint64_t over_budget = 0;   ///< connections answered 503 and closed, over the budget
  std::uint64_t accept_pauses = 0;  ///< accept() failures at the descriptor limit (each paused accepting)
};

class Server {
 public:
  static constexpr int kMaxClients = 8;
  static constexpr int kMaxConnections = 64;
  static constexpr std::size_t kMaxHeader = 8 * 1024, kMaxBody = 16 * 1024;
  static constexpr std::size_t kMaxQueued = 4, kMaxSignals = 32, kMaxMessage = 64 * 1024;
  /// Reads the page's files and binds; throws std::runtime_error naming what failed.
  Server(Hub& hub, ServerOptions o);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;
  void start();
  void stop();
  /// http://ADDR:PORT/?token=TOKEN
  std::string url() const;
  const std::string& token() const;
  unsigned short port() const;
  ServerStats stats() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// 32 hex digits from getrandom(2).
std::string random_token();

}  // namespace pneuma::live
