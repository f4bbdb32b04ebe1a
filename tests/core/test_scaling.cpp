// Issue 14, item 3: loading a graph is linear in its size. A chain of 100 000 blocks
// takes about ten times as long as one of 10 000 (main took 34 s for 100 000 blocks,
// some 80 times its 10 000). A ratio in one process, with a generous margin, not a
// wall-clock bound; the absolute figures are bench_load's.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "graph_fixture.hpp"

namespace {

double load_seconds(const std::string& text, int repeats) {
  double best = 1e9;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    auto g = pneuma::testing::load_yaml(text);
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
    EXPECT_GT(g->blocks().size(), 10000u);
  }
  return best;
}

TEST(Scaling, LoadingIsLinearInTheNumberOfBlocks) {
  const std::string small = pneuma::testing::gain_chain_yaml(10000), big = pneuma::testing::gain_chain_yaml(100000);
  const double t_small = load_seconds(small, 3), t_big = load_seconds(big, 2);
  const double ratio = t_big / t_small;
  std::printf("load: 10 000 blocks %.3f s, 100 000 blocks %.3f s, ratio %.1f (linear: 10)\n", t_small, t_big, ratio);
  EXPECT_LT(ratio, 25.0);
}

}  // namespace
