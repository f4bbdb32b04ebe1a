// Runs a graph: in simulated time (as fast as the CPU allows) or against the wall clock
// (--pace, --realtime: a dedicated thread on CLOCK_MONOTONIC with absolute sleeps),
// logging, stopping cleanly through the graph's safe state on SIGINT, SIGTERM, SIGHUP
// and SIGQUIT, on a block's fault or exception, on a NaN on a port and on a deadline
// missed beyond the graph's bound.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pneuma/runtime/events.hpp"
#include "pneuma/runtime/graph.hpp"
#include "pneuma/base/histogram.hpp"
#include "pneuma/runtime/logger.hpp"

namespace pneuma {

enum class Pacing { none, pace, realtime };

/// A service beside a run (services/control_server.hpp: the control socket): started
/// once the graph is active, stopped before it is deactivated, and given the stepping
/// thread between ticks for what must happen there (a swap's commit).
class RunService {
 public:
  virtual ~RunService() = default;
  /// `events` (when not null) records what the service changes, as it happens.
  virtual void start(EventLog* events) = 0;
  virtual void stop() = 0;
  /// Stepping thread, between two ticks. No allocation, no lock, no wait.
  virtual void on_tick_boundary() noexcept = 0;
  /// Stepping thread, after a tick and before it waits for the next. No allocation, no
  /// lock, no wait.
  virtual void after_tick() noexcept = 0;
  /// Published by the stepping thread (relaxed): the tick about to run, and in a paced run
  /// the wake-up lateness and the overrun and skip counts.
  std::atomic<std::int64_t> ticks{0}, overruns{0}, skipped{0}, last_wake_ns{0}, max_wake_ns{0};
};

/// Where a simulated run is, for a progress display (RunOptions::on_progress).
struct RunProgress {
  double t_s = 0.0, total_s = 0.0, wall_s = 0.0;
};

/// One executed tick's timing, for a live view (RunOptions::timing_tap).
struct TickTiming {
  std::int64_t tick, wake_ns, exec_ns;
};

struct RunOptions {
  std::int64_t ticks = 0;
  LogSink* sink = nullptr;         ///< null: no log
  std::vector<SignalRef> columns;  ///< what to log
  std::int64_t log_period_ticks = 1;
  /// A simulated run reports where it is about every 1024 ticks once a second of wall
  /// time has gone by, and once at the end when it reported before. Null: never.
  std::function<void(const RunProgress&)> on_progress;
  Pacing pacing = Pacing::none;
  int priority = 0;   ///< SCHED_FIFO priority with Pacing::realtime; 0 = the graph's
  int cpu = -2;       ///< CPU to pin to; -2 = the graph's, -1 = any
  bool time_blocks = true;  ///< per-block execution time histograms when paced
  RunService* service = nullptr;  ///< the control socket: started and stopped by run_graph
  /// Called (on the log writer's thread) when writing the log fails, with the reason.
  std::function<void(const std::string&)> on_log_error;
  /// Once the graph is active, before its first tick: the run has started (the caller
  /// puts its outputs in place, files.hpp's PendingFile). Not on the stepping path.
  std::function<void()> on_start;
  /// Where the events go as they happen (a file); null: a log in memory only. Either way
  /// RunResult::events has them all at the end.
  EventLog* events = nullptr;
  /// A second, decimated sampling of signals for a live view: a Logger of the caller's
  /// (FullPolicy::drop, started and stopped by the caller), sampled after each tick like
  /// the log. Null: none.
  Logger* tap = nullptr;
  /// Paced runs: each tick's wake-up lateness and execution time, pushed by the stepping
  /// thread (dropped when full, never waited for). Null: none.
  SpscQueue<TickTiming>* timing_tap = nullptr;
  /// This run's own stop request, besides the process's signal handlers: a signal number
  /// stored here (by another thread) stops the run after the tick as that signal would
  /// (safe state, stop event, "stopped by SIG..."). Null: none.
  const std::atomic<int>* stop = nullptr;
};

/// Timing of a wall-clock run.
struct TimingStats {
  std::string scheduler;  ///< "SCHED_FIFO 80, memory locked, CPU 1" or what fell back
  std::vector<std::string> warnings;
  Histogram wake;  ///< lateness of each wake-up against its deadline
  Histogram tick;  ///< execution time of each tick (all blocks)
  struct Group {
    std::string name;  ///< "period 1 ms offset 0 ms"
    std::vector<std::string> blocks;
    Histogram exec;
  };
  std::vector<Group> groups;
  std::vector<std::pair<std::string, Histogram>> blocks;  ///< schedule order
  std::int64_t executed = 0, overruns = 0, skipped = 0;
  std::vector<std::int64_t> overrun_ticks;  ///< the first 1000
  std::string json() const;
  std::string report() const;
};

struct RunResult {
  std::int64_t ticks = 0;  ///< ticks executed
  bool faulted = false;
  bool interrupted = false;
  std::string reason;  ///< fault or stop reason, with block and time
  std::uint64_t rows = 0, dropped = 0;
  std::string log_error;        ///< the log writer's first error ("" when none); also an event
  std::uint64_t log_lost = 0;   ///< rows the failed writer could not write
  double wall_s = 0.0;
  std::vector<Event> events;  ///< by tick
  TimingStats timing;  ///< filled by paced runs
};

/// Every signal whose default action ends the process requests a clean stop, as SIGTERM
/// does (safe state, log flushed, events and statistics written): SIGINT, SIGTERM,
/// SIGHUP (a closed terminal or ssh session), SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM,
/// SIGVTALRM, SIGPROF, SIGIO, SIGPWR, SIGSTKFLT, SIGXCPU and the real-time signals; so do
/// SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGTRAP, SIGSYS and SIGABRT when another process
/// sends them (kill), while the same signals raised by a fault of this process keep their
/// default action (its state cannot be trusted). SIGPIPE and SIGXFSZ are ignored, so that
/// a closed pipe or a file size limit is a write error and not the end of the run.
/// SIGKILL and SIGSTOP cannot be handled.
void install_stop_handlers();
bool stop_requested();
/// The signal that asked for the stop (0: none).
int stop_signal();
void clear_stop_request();
/// "SIGINT", "SIGUSR1", "SIGRTMIN+3", ... ("signal N" for a number no signal has).
std::string signal_name(int sig);
/// "stopped by SIGUSR1": the safe state's reason, in storage that outlives the run.
const char* stop_reason(int sig);

RunResult run_graph(Graph& g, const RunOptions& opts);

/// Log columns from the graph's log section (or every output); errors go to diags.
std::vector<SignalRef> log_columns(const Graph& g, Diagnostics& diags);

}  // namespace pneuma
