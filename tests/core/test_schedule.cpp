// Static schedule, feedback through delaying blocks, rate groups and integer time.
#include <gtest/gtest.h>

#include <cmath>

#include "graph_fixture.hpp"

using pneuma::testing::load_yaml;
using pneuma::testing::run_yaml;

namespace {

TEST(Schedule, ProducersRunBeforeConsumersWhateverTheDeclarationOrder) {
  auto g = load_yaml(R"(
tick: 1ms
blocks:
  out: {type: basic.gain, params: {k: 10}, inputs: {u: mid.y}}
  mid: {type: basic.gain, params: {k: 2}, inputs: {u: src.y}}
  src: {type: basic.step}
)");
  std::vector<std::string> order;
  for (int b : g->schedule()) order.push_back(g->blocks()[b].name);
  EXPECT_EQ(order, (std::vector<std::string>{"src", "mid", "out"}));
  auto run = pneuma::testing::run_graph(*g, 0.001);
  EXPECT_DOUBLE_EQ(run.column("out.y")[0], 20.0);  // same tick, no stale value
}

TEST(Schedule, TiesKeepDeclarationOrder) {
  auto g = load_yaml("tick: 1ms\nblocks:\n  b: {type: basic.step}\n  a: {type: basic.step}\n  c: {type: basic.step}\n");
  std::vector<std::string> order;
  for (int b : g->schedule()) order.push_back(g->blocks()[b].name);
  EXPECT_EQ(order, (std::vector<std::string>{"b", "a", "c"}));
}

TEST(Schedule, DelayBreaksALoopAndActsAsOneTickDelay) {
  // acc = u + z^-1 acc: a discrete integrator of a unit step, acc(k) = k + 1
  auto run = run_yaml(R"(
tick: 1ms
blocks:
  acc: {type: basic.sum, inputs: {u1: one.y, u2: d.y}}
  d: {type: basic.delay, inputs: {u: acc.y}}
  one: {type: basic.constant, params: {value: [1]}}
log: {signals: [acc.y, d.y]}
)",
                     0.01);
  ASSERT_EQ(run.t.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_DOUBLE_EQ(run.column("acc.y")[k], static_cast<double>(k + 1));
    EXPECT_DOUBLE_EQ(run.column("d.y")[k], static_cast<double>(k));
  }
}

TEST(Schedule, SelfLoopWithoutDelayIsAnAlgebraicLoop) {
  const auto d = pneuma::testing::check_yaml("tick: 1ms\nblocks:\n  g: {type: basic.gain, inputs: {u: g.y}}\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("algebraic loop: g.y -> g.u -> g.y"), std::string::npos) << d[0].message;
}

TEST(RateGroups, BlockRunsEveryPeriodFromItsOffset) {
  auto run = run_yaml(R"(
tick: 1ms
blocks:
  clock: {type: basic.ramp, params: {slope: 1000}}
  slow: {type: basic.zoh, period: 10ms, offset: 3ms, inputs: {u: clock.y}}
)",
                      0.03);
  const auto& y = run.column("slow.y");
  EXPECT_DOUBLE_EQ(y[2], 0.0);   // not run yet
  EXPECT_DOUBLE_EQ(y[3], 3.0);   // first run at tick 3
  EXPECT_DOUBLE_EQ(y[12], 3.0);  // held
  EXPECT_DOUBLE_EQ(y[13], 13.0);
  EXPECT_DOUBLE_EQ(y[23], 23.0);
}

TEST(RateGroups, SlowFilterUsesItsOwnPeriod) {
  auto run = run_yaml(R"(
tick: 1ms
blocks:
  u: {type: basic.step}
  f: {type: basic.lowpass, period: 2ms, params: {tau: 10ms}, inputs: {u: u.y}}
)",
                      0.02);
  // runs at ticks 0, 2, 4, ...; after its m-th run y = 1 - a^m with a = exp(-2/10)
  const double a = std::exp(-0.2);
  EXPECT_NEAR(run.column("f.y")[10], 1.0 - std::pow(a, 5), 1e-14);
  EXPECT_NEAR(run.column("f.y")[11], 1.0 - std::pow(a, 5), 1e-14);
}

TEST(Time, IsComputedFromTheTickCountNotAccumulated) {
  auto g = load_yaml("tick: 1ms\nblocks:\n  r: {type: basic.ramp}\nlog: {signals: [r.y], period: 1s}\n");
  auto run = pneuma::testing::run_graph(*g, 1000.0);
  ASSERT_EQ(run.t.size(), 1000u);
  EXPECT_EQ(run.column("r.y").back(), 999.0);  // exactly: 999000000000 ns * 1e-9
  EXPECT_EQ(g->ticks_done(), 1000000);
}

}  // namespace

namespace {

// A graph whose blocks all run at every tick takes tick()'s path without rate-group
// countdowns: every block is due at every tick, the schedule order holds, and a graph
// with one slower block takes the counting path and keeps its phase.
TEST(Schedule, SingleRateGraphRunsEveryBlockAtEveryTickWithoutCountdowns) {
  auto g = load_yaml(R"(
tick: 1ms
blocks:
  u:   {type: basic.ramp, params: {slope: 1000}}
  d:   {type: basic.delay, inputs: {u: u.y}}
  out: {type: basic.sum, params: {signs: "+-"}, inputs: {u1: u.y, u2: d.y}}
)");
  EXPECT_TRUE(g->single_rate());
  g->activate();
  std::string why;
  const auto y = g->signals("out.y", why);
  ASSERT_TRUE(y) << why;
  for (int k = 0; k < 5; ++k) {
    g->tick();
    for (std::size_t b = 0; b < g->schedule().size(); ++b) EXPECT_TRUE(g->due(b));
    // u(k) − u(k−1) = 1 after the first tick: the delay's update ran after every step
    EXPECT_NEAR((*y)[0].read(), k == 0 ? 0.0 : 1.0, 1e-9) << "tick " << k;
  }
  EXPECT_EQ(g->ticks_done(), 5);

  auto m = load_yaml(R"(
tick: 1ms
blocks:
  u: {type: basic.ramp, params: {slope: 1000}}
  h: {type: basic.gain, period: 2ms, offset: 1ms, inputs: {u: u.y}}
)");
  EXPECT_FALSE(m->single_rate());
  m->activate();
  const auto hy = m->signals("h.y", why);
  ASSERT_TRUE(hy) << why;
  for (int k = 0; k < 6; ++k) {
    m->tick();
    EXPECT_EQ(m->due(1), k % 2 == 1) << "tick " << k;
    EXPECT_NEAR((*hy)[0].read(), k == 0 ? 0.0 : static_cast<double>(k % 2 == 1 ? k : k - 1), 1e-9) << "tick " << k;
  }
}

}  // namespace
