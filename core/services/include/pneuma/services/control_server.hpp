// The live control channel of a running graph: a Unix domain socket (mode 0600), one
// request per connection, one JSON object per line each way (so that values keep their
// spaces, paths and vectors, and answers are read by programs as easily as by people):
//   {"op": "swap", "block": "imp", "type": "impedance.hammerstein",
//    "params": {"K_d": "10N/mm", "alpha0": [0, 0, 1, 0]}, "library": "/path/to/lib.so"}
//        replace a block ("type" left out or "-": the same type, new parameters)
//   {"op": "set", "blocks": {"imp": {"gamma_scale": "2e6"}, "amp": {"k": 3}}}
//        new parameters, state kept: one swap per block, all committed at the same tick
//        boundary (in the order given; if one is refused the later ones are not made)
//   {"op": "status"}
//        tick counters, wake-up latency, every block with its type, library and period
// Every answer is an object with "ok": true and the facts (status; or the tick the
// change took effect, the tick it was asked at, and "changes": [{block, from, to,
// params}]), or "ok": false and "error": the reason. Parameter values are YAML values
// as a graph file takes them: strings ("10N/mm"), numbers, booleans, arrays, objects.
// Swaps are prepared on the server's thread and committed by the stepping thread at the
// next tick boundary (on_tick_boundary()).
//
// No client can stop or stall the run: the server serves up to kMaxClients connections
// at once from one poll loop (a slow client holds only its own slot; fewer when the
// descriptor limit is low, one more answered "busy" and closed; accepting pauses at the
// descriptor limit: pneuma/base/listeners.hpp), each request has
// one deadline for the whole of it (kRequestMs from the connection, never restarted by
// a byte), answers are sent with MSG_NOSIGNAL (a client that hung up is a closed
// connection, not a SIGPIPE), and the stepping thread only ever pops a pointer from a
// lock-free queue. A client whose peer credentials (SO_PEERCRED) are neither this
// process's user nor root is refused.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "pneuma/runtime/events.hpp"
#include "pneuma/runtime/graph.hpp"
#include "pneuma/runtime/runner.hpp"
#include "pneuma/base/json.hpp"
#include "pneuma/base/listeners.hpp"
#include "pneuma/runtime/swap.hpp"
#include "pneuma/spsc_queue.hpp"

namespace pneuma {

/// One change of a request: a block, its new type ("" = the same), a library to load it
/// from ("" = the graph's) and the parameters given (a map, possibly empty).
struct ControlChange {
  std::string block, type, library;
  YNode params;
};

/// A request line as the server reads it before it acts: "status" (no changes), "swap" (one
/// change) or "set" (one or more, in the order given).
struct ControlRequest {
  std::string op;
  std::vector<ControlChange> changes;
};

/// Reads and checks a request line field by field (the JSON within the server's limits,
/// "op", the fields of its op and their types, no null parameter). Throws
/// std::runtime_error with the answer's error text: what is wrong and what is expected.
/// Whether the blocks, types and values are right is for the graph (prepare_swap).
ControlRequest parse_control_request(std::string_view line);

class ControlServer final : public RunService {
 public:
  static constexpr int kMaxClients = 16;
  static constexpr int kRequestMs = 2000;   ///< to receive a whole request line
  static constexpr int kAnswerMs = 2000;    ///< to send the answer
  static constexpr std::size_t kMaxLine = 64 * 1024;

  /// Binds the socket; throws std::runtime_error naming the path and the reason.
  ControlServer(Graph& g, std::string path);
  ~ControlServer() override;
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  /// Serves from a thread of its own; the swaps and sets it makes are recorded in
  /// `events` too when given (as they are committed).
  void start(EventLog* events = nullptr) override;
  void stop() override;
  /// Stepping thread, after a tick and before it waits for the next: takes a pending batch
  /// and warms its plans (warm_swap) in the slack, so that the boundary only commits.
  /// No allocation, no lock, no wait.
  void after_tick() noexcept override {
    if (ready_ != nullptr) return;
    Batch* b = nullptr;
    if (!to_rt_.try_pop(b)) return;
    if (!take(*b)) return;
    warm(*b);
    ready_ = b;
  }
  /// Stepping thread, between two ticks: commits the batch after_tick() warmed, or a
  /// pending one, unless the server has given up on it. No allocation, no lock, no wait.
  void on_tick_boundary() noexcept override {
    Batch* b = ready_;
    ready_ = nullptr;
    if (b == nullptr && (!to_rt_.try_pop(b) || !take(*b))) return;
    commit(*b);
  }
  /// Swaps and parameter changes made through the socket (after stop()).
  std::vector<Event> events() const;
  /// The status answer (what {"op": "status"} gets).
  Json status() const;
  const std::string& path() const { return path_; }

 private:
  struct Client;
  struct InFlight;
  /// The swaps of one request, committed at one tick boundary. `claim`: 0 queued, 1 taken
  /// by the stepping thread, 2 given up by the server (the stepping thread then leaves
  /// it alone); `done` is set by the stepping thread after the last commit.
  struct Batch {
    std::vector<SwapPlan*> plans;
    std::atomic<int> claim{0};
    std::atomic<bool> done{false};
  };
  void serve();
  void accept_clients();
  void read_from(Client& c);
  void write_to(Client& c);
  void reply(Client& c, const std::string& text);
  void reply_error(Client& c, const std::string& why);
  void request(Client& c, const std::string& line);
  using Change = ControlChange;
  void start_swaps(Client& c, const char* kind, std::vector<Change> changes);
  void poll_swap(bool stopping);
  void commit(Batch& b) noexcept;
  void warm(const Batch& b) noexcept;
  /// Claims a queued batch for the stepping thread; false when the server gave up on it.
  static bool take(Batch& b) noexcept {
    int expected = 0;
    return b.claim.compare_exchange_strong(expected, 1, std::memory_order_acq_rel);
  }

  Graph& g_;
  std::string path_;
  int fd_ = -1;
  unsigned long long ino_ = 0;  // the socket file this server made (removed only if still there)
  int wake_[2] = {-1, -1};
  std::thread thread_;
  std::vector<std::unique_ptr<Client>> clients_;
  int budget_ = kMaxClients;  // connection_budget(kMaxClients)
  std::chrono::steady_clock::time_point accept_after_{};  // accepting paused until (descriptor limit)
  ListenerCounts counts_;
  std::unique_ptr<InFlight> in_flight_;  // one request at a time: commits never overlap
  std::vector<std::unique_ptr<InFlight>> abandoned_;  // given up on while queued; freed after the run
  SpscQueue<Batch*> to_rt_{4};
  Batch* ready_ = nullptr;  // claimed and warmed by after_tick(), committed at the next boundary (stepping thread only)
  EventLog* log_ = nullptr;
  mutable std::mutex events_mutex_;  // server thread vs the caller of events(); never the stepping thread
  std::vector<Event> events_;
};

/// Client side: sends one request line, returns the answer line ("error: ..." when the
/// socket cannot be reached, when its listener runs as another user than this process
/// and root, or when no whole answer comes within `timeout_ms` in all).
std::string control_request(const std::string& socket_path, const std::string& line, int timeout_ms = 5000);
/// The same with a JSON request and answer: {"ok": false, "error": ...} when the socket
/// cannot be reached or the answer is no JSON object.
Json control_call(const std::string& socket_path, const Json& request, int timeout_ms = 5000);

}  // namespace pneuma
