// Shared by the simulated and the wall-clock loops: one tick with fault handling.
#pragma once

#include "pneuma/runtime/runner.hpp"

namespace pneuma::detail {

class TickRunner {
 public:
  TickRunner(Graph& g, RunResult& r, Logger* logger, EventLog& events, bool nan_check, Logger* tap = nullptr,
             const std::atomic<int>* stop = nullptr)
      : g_(g), r_(r), logger_(logger), tap_(tap), stop_(stop), events_(events), nan_check_(nan_check) {}
  /// Runs tick n; false when the run must stop (fault or signal; safe state entered).
  /// With `block_ns`, each block's execution time is written there (Graph::tick_timed).
  bool run_one(std::int64_t n, std::int64_t* block_ns = nullptr);
  /// A fault found outside the tick (a missed deadline); the caller enters the safe state.
  void fail(std::int64_t n, const char* kind, const std::string& block, const std::string& why);
  RunResult& result() { return r_; }
  Logger* logger() { return logger_; }

 private:
  Graph& g_;
  RunResult& r_;
  Logger* logger_;
  Logger* tap_;  // RunOptions::tap
  const std::atomic<int>* stop_;  // RunOptions::stop
  EventLog& events_;
  std::size_t swaps_seen_ = 0;  // scheduled swaps already posted to events_
  bool nan_check_;
};

void run_paced(Graph& g, const RunOptions& o, TickRunner& tr, RunResult& r);

}  // namespace pneuma::detail
