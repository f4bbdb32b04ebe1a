// The live control channel of a running graph: a Unix domain socket (mode 0600), one
// request per connection, one line each:
//   swap BLOCK TYPE [KEY=VALUE]... [library=PATH]   replace a block (TYPE "-" = same type)
//   set BLOCK.PARAM=VALUE...                         new parameters, state kept (a swap)
//   status                                          blocks, types, libraries, tick counters
// The answer starts with "ok" or "error:". Swaps are prepared on the server's thread and
// committed by the stepping thread at the next tick boundary (on_tick_boundary()).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "pneuma/core/graph.hpp"
#include "pneuma/core/runner.hpp"
#include "pneuma/core/spsc_queue.hpp"

namespace pneuma {

struct SwapPlan;

class ControlServer {
 public:
  /// Binds the socket; throws std::runtime_error naming the path and the reason.
  ControlServer(Graph& g, std::string path);
  ~ControlServer();
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  void start();
  void stop();
  /// Stepping thread, between two ticks: commits a pending swap. No allocation, no lock.
  void on_tick_boundary() noexcept {
    SwapPlan* p = nullptr;
    if (to_rt_.try_pop(p)) commit(*p);
  }
  /// Published by the stepping thread for `status`.
  std::atomic<std::int64_t> ticks{0}, overruns{0}, skipped{0}, last_wake_ns{0}, max_wake_ns{0};
  /// Swaps and parameter changes made through the socket (after stop()).
  std::vector<Event> events() const;
  const std::string& path() const { return path_; }

 private:
  void serve();
  std::string handle(const std::string& line);
  std::string do_swap(const std::string& block, const std::string& type, const std::vector<std::string>& kv,
                      const std::string& library, const char* kind);
  std::string status() const;
  void commit(SwapPlan& p) noexcept;

  Graph& g_;
  std::string path_;
  int fd_ = -1;
  int wake_[2] = {-1, -1};
  std::thread thread_;
  SpscQueue<SwapPlan*> to_rt_{4};
  mutable std::mutex events_mutex_;  // server thread vs the caller of events(); never the stepping thread
  std::vector<Event> events_;
};

/// Client side: sends one request line, returns the answer ("error: ..." when the
/// socket cannot be reached).
std::string control_request(const std::string& socket_path, const std::string& line, int timeout_ms = 5000);

}  // namespace pneuma
