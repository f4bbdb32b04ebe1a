// `pneuma run --live`: everything a run needs for its live page, built before the run
// and handed to run_graph through RunOptions::tap and RunOptions::timing_tap.
#pragma once

#include <memory>
#include <string>

#include "pneuma/runtime/graph.hpp"
#include "pneuma/runtime/runner.hpp"
#include "pneuma/live/hub.hpp"
#include "pneuma/live/server.hpp"

namespace pneuma::live {

/// "", "ADDR", "ADDR:PORT", ":PORT" or "[V6]:PORT" into address and port (127.0.0.1 and 0,
/// a free port, when left out); false with `why` when it cannot be read.
bool parse_listen(const std::string& text, std::string& address, unsigned short& port, std::string& why);

/// Where the installed page's files are, or this source tree's tools/live/www.
std::string www_dir();

/// The page's static facts about a graph: its blocks in schedule order (type, period,
/// inputs with their sources, outputs, parameters with units, ranges and the values
/// configured), the block types of the libraries it loaded (for the swap form), the
/// columns its log section names ("log_signals", empty when it logs every signal) and its
/// roles ("roles": name, signal, the columns holding the signal's elements).
Json graph_info(const Graph& g);

/// A private folder (mkdtemp, mode 0700) holding the control socket a page's set and
/// swap go through when the run has no --socket; removed with the socket at the end.
class PrivateSocket {
 public:
  PrivateSocket();
  ~PrivateSocket();
  PrivateSocket(const PrivateSocket&) = delete;
  PrivateSocket& operator=(const PrivateSocket&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string dir_, path_;
};

class LiveRun {
 public:
  static constexpr std::size_t kRingRows = 4096;  ///< about 68 s of rows at 60 a second
  /// Binds the server (throws std::runtime_error naming what failed). `events` is the
  /// run's EventLog (the page's events log); `control_socket` where set and swap go.
  LiveRun(const Graph& g, const ServerOptions& o, const EventLog* events);
  ~LiveRun();
  /// Sets ro.tap and ro.timing_tap.
  void attach(RunOptions& ro);
  void start();
  void stop();
  std::string url() const { return server_->url(); }
  ServerStats stats() const { return server_->stats(); }
  std::uint64_t tap_dropped() const { return tap_ ? tap_->dropped() : 0; }

 private:
  std::unique_ptr<Hub> hub_;
  LiveSink sink_;
  std::unique_ptr<Logger> tap_;
  SpscQueue<TickTiming> timing_{8192};
  std::unique_ptr<Server> server_;
  bool started_ = false;
};

}  // namespace pneuma::live
