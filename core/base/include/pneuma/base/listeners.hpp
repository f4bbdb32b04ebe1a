// What every listener beside a run keeps to (the control socket, the live page), so that no
// client, however many connections it opens, takes the descriptors the run, its logs and the
// other listener need, or a core:
// - a connection budget: at most connection_budget(wanted) connections open at once; one more
//   is answered at once (one line where the protocol has one) and closed, before it costs a
//   buffer or a session;
// - a pause at the descriptor limit: when accept() fails for want of descriptors or memory,
//   the listener stops accepting for kAcceptPause (the connections already open are served
//   meanwhile) instead of trying again at once, which spins a core while the connection
//   waits in the kernel's queue.
#pragma once

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>

namespace pneuma {

inline constexpr std::chrono::milliseconds kAcceptPause{100};

/// `wanted`, or an eighth of this process's descriptor limit (RLIMIT_NOFILE) when that is
/// less (at least 1): both listeners at their budgets leave three quarters to the run.
inline int connection_budget(int wanted) {
  rlimit r{};
  if (::getrlimit(RLIMIT_NOFILE, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return wanted;
  const auto eighth = static_cast<long long>(r.rlim_cur / 8);
  return static_cast<int>(std::max<long long>(1, std::min<long long>(wanted, eighth)));
}

/// accept(2) failed with `err` for want of descriptors or memory: pause accepting.
inline bool accept_must_pause(int err) { return err == EMFILE || err == ENFILE || err == ENOBUFS || err == ENOMEM; }

/// A listener's counters, read by its status/stats (any thread).
struct ListenerCounts {
  std::atomic<std::uint64_t> over_budget{0};  ///< connections answered "busy" and closed
  std::atomic<std::uint64_t> pauses{0};       ///< accept() failures that paused accepting
};

}  // namespace pneuma
