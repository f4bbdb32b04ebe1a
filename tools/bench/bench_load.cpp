// Graph loading time against the number of blocks: a chain of N basic.gain blocks read,
// checked, configured, wired and scheduled (Graph::from_text), reported with the ratio of
// each size to the 10 000-block one in the same process (linear: the size ratio).
//   build/bin/bench_load
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>

#include "graph_fixture.hpp"

namespace {

void BM_LoadChain(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string text = pneuma::testing::gain_chain_yaml(n);
  for (auto _ : state) {
    auto g = pneuma::testing::load_yaml(text);
    benchmark::DoNotOptimize(g.get());
  }
  state.counters["blocks"] = n;
  state.counters["bytes"] = static_cast<double>(text.size());
}

BENCHMARK(BM_LoadChain)->Arg(10000)->Arg(30000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(2);

class ScalingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Iteration && !r.error_occurred)
        ms_[static_cast<int>(r.counters.at("blocks").value)] = r.GetAdjustedRealTime();
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    if (!ms_.count(10000)) return;
    std::printf("\nscaling against 10 000 blocks (same process; linear = size ratio):\n");
    for (const auto& [n, t] : ms_)
      std::printf("  %7d blocks  %9.1f ms  %7.2f us/block  time ratio %6.2f for size ratio %5.1f\n", n, t,
                  1e3 * t / n, t / ms_[10000], n / 10000.0);
  }

 private:
  std::map<int, double> ms_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  ScalingReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  benchmark::Shutdown();
}
