#include "pneuma/analysis/simulate.hpp"

#include <stdexcept>

#include "pneuma/base/units.hpp"

namespace pneuma::analysis {

std::int64_t run_ticks(const Graph& g, std::optional<std::int64_t> duration_ns) {
  const auto dur = duration_ns ? duration_ns : g.spec().duration_ns;
  if (!dur)
    throw std::invalid_argument(g.spec().file + ": no duration: add 'duration: 10s' to the graph or pass a duration");
  if (*dur < 0) throw std::invalid_argument("duration " + format_duration(*dur) + " is negative");
  if (*dur % g.tick_ns() != 0)
    throw std::invalid_argument("duration " + format_duration(*dur) + " is not a whole multiple of the tick (" +
                                format_duration(g.tick_ns()) + ")");
  return *dur / g.tick_ns();
}

std::vector<SignalRef> resolve_signals(const Graph& g, const std::vector<std::string>& names) {
  if (names.empty()) {
    Diagnostics d;
    auto cols = log_columns(g, d);
    if (!d.empty()) throw GraphError(std::move(d));
    return cols;
  }
  std::vector<SignalRef> out;
  for (const auto& n : names) {
    std::string why;
    auto s = g.signals(n, why);
    if (!s) throw std::invalid_argument("unknown signal '" + n + "': " + why);
    out.insert(out.end(), s->begin(), s->end());
  }
  return out;
}

SignalRef resolve_scalar(const Graph& g, const std::string& name, const std::string& what) {
  std::string why;
  auto s = g.port_signals(name, why);
  if (!s) throw std::invalid_argument(what + ": unknown signal '" + name + "': " + why);
  if (s->size() != 1)
    throw std::invalid_argument(what + ": '" + name + "' has " + std::to_string(s->size()) +
                                " elements; name one of them, e.g. '" + name + "[0]'");
  return s->front();
}

void check_array_budget(std::int64_t ticks, std::size_t columns, std::int64_t period_ticks) {
  period_ticks = period_ticks < 1 ? 1 : period_ticks;
  const auto rows = static_cast<std::uint64_t>(ticks < 0 ? 0 : ticks) / static_cast<std::uint64_t>(period_ticks) + 2;
  const std::uint64_t per_row = columns + 1;
  if (rows > kMaxArrayValues / per_row)
    throw std::invalid_argument("a run of " + std::to_string(ticks) + " ticks logging " + std::to_string(columns) +
                                " signals keeps " + std::to_string(rows) + " rows of " + std::to_string(per_row) +
                                " values in memory, more than the " + std::to_string(kMaxArrayValues) +
                                " values (2 GiB) a run into memory may hold: shorten it, log fewer signals or "
                                "less often, or run it with a log file (pneuma run --log)");
}

ArrayRun run_into_arrays(Graph& g, std::vector<SignalRef> columns, std::int64_t ticks, std::int64_t period_ticks,
                         const std::atomic<int>* stop) {
  check_array_budget(ticks, columns.size(), period_ticks);
  ArrayRun out;
  period_ticks = period_ticks < 1 ? 1 : period_ticks;
  // the rows of the ticks, and the safe state's row after a fault
  const auto rows = static_cast<std::size_t>((ticks + period_ticks - 1) / period_ticks + 1);
  out.sink = std::make_unique<MemorySink>(columns, rows);
  RunOptions ro;
  ro.ticks = ticks;
  ro.columns = std::move(columns);
  ro.log_period_ticks = period_ticks;
  ro.sink = out.sink.get();
  ro.stop = stop;
  out.result = run_graph(g, ro);
  return out;
}

}  // namespace pneuma::analysis
