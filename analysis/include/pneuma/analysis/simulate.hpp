// One graph simulated into typed arrays, as `pneuma run` would log it: what pneuma test,
// the reproduction, the sweep engine, the Python module's Graph.run() and the tests'
// fixtures share (the CLI's checks, the same messages).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pneuma/runtime/logger.hpp"
#include "pneuma/runtime/graph.hpp"
#include "pneuma/runtime/runner.hpp"

namespace pneuma::analysis {

/// Ticks of a run of `duration_ns` (the graph's own when not given). Throws
/// std::invalid_argument when there is none, it is negative or not a whole number of ticks.
std::int64_t run_ticks(const Graph& g, std::optional<std::int64_t> duration_ns);
/// The signals named ("blk.port", "blk.port[i]", "blk", "all"; a vector port expands to
/// its elements); empty `names`: the graph's log section, as `pneuma run` logs it.
/// Throws GraphError (located at the log section) or std::invalid_argument (unknown name).
std::vector<SignalRef> resolve_signals(const Graph& g, const std::vector<std::string>& names);
/// Exactly one element: a metric's argument. Throws std::invalid_argument.
SignalRef resolve_scalar(const Graph& g, const std::string& name, const std::string& what);

struct ArrayRun {
  std::unique_ptr<MemorySink> sink;
  RunResult result;
};
/// The most values a run kept in memory may hold, rows × (columns + t): 2^28 words, 2 GiB
/// (`pneuma test`, Python's Graph.run(), sweeps: a longer run streams to a log file).
inline constexpr std::uint64_t kMaxArrayValues = 1ull << 28;

/// Throws std::invalid_argument saying the rows, the columns and the limit when a run of
/// `ticks` logging `columns` signals every `period_ticks` would hold more than kMaxArrayValues.
void check_array_budget(std::int64_t ticks, std::size_t columns, std::int64_t period_ticks);

/// Runs `ticks` ticks logging `columns` every `period_ticks` into a MemorySink (its rows
/// reserved: the tick does not wait on a reallocation). Checks the budget first. `stop`:
/// RunOptions::stop.
ArrayRun run_into_arrays(Graph& g, std::vector<SignalRef> columns, std::int64_t ticks, std::int64_t period_ticks,
                         const std::atomic<int>* stop = nullptr);

}  // namespace pneuma::analysis
