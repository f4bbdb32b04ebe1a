// (a) Per-tick cost of a chain of N gain blocks against a hand-written loop doing the
// same arithmetic into the same kind of memory, in one process.
//   build/tools/bench/bench_core   (or: build/bin/bench_core)
#include <benchmark/benchmark.h>

#include <vector>

#include "graph_fixture.hpp"
#include "ratio_reporter.hpp"

namespace {

void BM_GraphChain(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto g = pneuma::testing::load_yaml(pneuma::testing::gain_chain_yaml(n));
  g->activate();
  for (auto _ : state) g->tick();
  state.counters["blocks"] = n;
}

// The same arithmetic written by hand: each stage reads the previous stage's value from
// memory and writes its own, as the blocks do through their ports.
void BM_HandChain(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<double> k(static_cast<std::size_t>(n), 1.0000001), y(static_cast<std::size_t>(n) + 1, 0.0);
  double* yp = y.data();
  const double* kp = k.data();
  for (auto _ : state) {
    yp[0] = 1.5;
    for (int i = 0; i < n; ++i) yp[i + 1] = kp[i] * yp[i];
    benchmark::ClobberMemory();
  }
  state.counters["blocks"] = n;
}

BENCHMARK(BM_GraphChain)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_HandChain)->Arg(10)->Arg(100)->Arg(1000);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pneuma::bench::RatioReporter rep(std::vector<std::pair<std::string, std::string>>{{"BM_GraphChain", "BM_HandChain"}});
  benchmark::RunSpecifiedBenchmarks(&rep);
  benchmark::Shutdown();
}
