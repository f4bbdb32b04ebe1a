// The live control channel of a running graph: a Unix domain socket (mode 0600), one
// request per connection, one line each:
//   swap BLOCK TYPE [KEY=VALUE]... [library=PATH]   replace a block (TYPE "-" = same type)
//   set BLOCK.PARAM=VALUE...                         new parameters, state kept (a swap)
//   status                                          blocks, types, libraries, tick counters
// The answer starts with "ok" or "error:". Swaps are prepared on the server's thread and
// committed by the stepping thread at the next tick boundary (on_tick_boundary()).
//
// No client can stop or stall the run: the server serves up to kMaxClients connections
// at once from one poll loop (a slow client holds only its own slot), each request has
// one deadline for the whole of it (kRequestMs from the connection, never restarted by
// a byte), answers are sent with MSG_NOSIGNAL (a client that hung up is a closed
// connection, not a SIGPIPE), and the stepping thread only ever pops a pointer from a
// lock-free queue. A client whose peer credentials (SO_PEERCRED) are neither this
// process's user nor root is refused.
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
#include "pneuma/core/swap.hpp"

namespace pneuma {

class ControlServer {
 public:
  static constexpr int kMaxClients = 16;
  static constexpr int kRequestMs = 2000;   ///< to receive a whole request line
  static constexpr int kAnswerMs = 2000;    ///< to send the answer
  static constexpr std::size_t kMaxLine = 64 * 1024;

  /// Binds the socket; throws std::runtime_error naming the path and the reason.
  ControlServer(Graph& g, std::string path);
  ~ControlServer();
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  void start();
  void stop();
  /// Stepping thread, between two ticks: commits a pending swap unless the server has
  /// given up on it. No allocation, no lock, no wait.
  void on_tick_boundary() noexcept {
    SwapPlan* p = nullptr;
    if (!to_rt_.try_pop(p)) return;
    int expected = 0;
    if (p->claim.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) commit(*p);
  }
  /// Published by the stepping thread for `status`.
  std::atomic<std::int64_t> ticks{0}, overruns{0}, skipped{0}, last_wake_ns{0}, max_wake_ns{0};
  /// Swaps and parameter changes made through the socket (after stop()).
  std::vector<Event> events() const;
  const std::string& path() const { return path_; }

 private:
  struct Client;
  struct InFlight;
  void serve();
  void accept_clients();
  void read_from(Client& c);
  void write_to(Client& c);
  void reply(Client& c, const std::string& text);
  void request(Client& c, const std::string& line);
  void start_swap(Client& c, const std::string& block, const std::string& type, const std::vector<std::string>& kv,
                  const std::string& library, const char* kind);
  void poll_swap(bool stopping);
  std::string status() const;
  void commit(SwapPlan& p) noexcept;

  Graph& g_;
  std::string path_;
  int fd_ = -1;
  unsigned long long ino_ = 0;  // the socket file this server made (removed only if still there)
  int wake_[2] = {-1, -1};
  std::thread thread_;
  std::vector<std::unique_ptr<Client>> clients_;
  std::unique_ptr<InFlight> in_flight_;  // one swap at a time: commits never overlap
  std::vector<std::unique_ptr<SwapPlan>> abandoned_;  // given up on while queued; freed after the run
  SpscQueue<SwapPlan*> to_rt_{4};
  mutable std::mutex events_mutex_;  // server thread vs the caller of events(); never the stepping thread
  std::vector<Event> events_;
};

/// Client side: sends one request line, returns the answer ("error: ..." when the
/// socket cannot be reached, when its listener runs as another user than this process
/// and root, or when no whole answer comes within `timeout_ms` in all).
std::string control_request(const std::string& socket_path, const std::string& line, int timeout_ms = 5000);

}  // namespace pneuma
