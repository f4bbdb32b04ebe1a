// Runs a graph in simulated time (as fast as the CPU allows), logging, stopping cleanly
// on SIGINT/SIGTERM and on faults through the graph's safe state.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pneuma/core/graph.hpp"
#include "pneuma/core/logger.hpp"

namespace pneuma {

struct RunOptions {
  std::int64_t ticks = 0;
  LogSink* sink = nullptr;         ///< null: no log
  std::vector<SignalRef> columns;  ///< what to log
  std::int64_t log_period_ticks = 1;
  bool progress = false;  ///< progress bar on stderr after one second of wall time
};

struct RunResult {
  std::int64_t ticks = 0;  ///< ticks executed
  bool faulted = false;
  bool interrupted = false;
  std::string reason;  ///< fault or stop reason, with block and time
  std::uint64_t rows = 0, dropped = 0;
  double wall_s = 0.0;
};

/// SIGINT and SIGTERM request a clean stop (safe state, log flushed).
void install_stop_handlers();
bool stop_requested();
void clear_stop_request();

RunResult run_graph(Graph& g, const RunOptions& opts);

/// Log columns from the graph's log section (or every output); errors go to diags.
std::vector<SignalRef> log_columns(const Graph& g, Diagnostics& diags);

}  // namespace pneuma
