// Graph-level tests of safety.supervisor on synthetic signals: a force ramp through the
// limit, valve commands from a constant, a reset pulse (basic.saturation's `active`).
#include <gtest/gtest.h>

#include "graph_helpers.hpp"

namespace ct = pneuma::control_test;
using pneuma::testing::run_yaml;

namespace {
// F rises 10 N/s from 0 to 25 N at 2.5 s, then falls; the limit is 20 N (crossed at
// 2.0 s and again on the way down at 3.0 s). The reset pulse starts at `reset_at`.
const char* kSafety = R"(
tick: 1ms
duration: 6s
blocks:
  up:    {type: basic.ramp, params: {slope: 10}}
  down:  {type: basic.ramp, params: {slope: -20, start: 2.5s}}
  f:     {type: basic.sum, params: {signs: "++"}, inputs: {u1: up.y, u2: down.y}}
  nan:   {type: basic.constant, params: {value: [0.0, 0.0]}}
  rst:   {type: basic.step, params: {time: {{reset_at}}, final: 2}}
  pulse: {type: basic.saturation, params: {lower: -1, upper: 1}, inputs: {u: rst.y}}
  sup:   {type: safety.supervisor, params: {force_limit: 20N, safe_state: {{safe}}},
          inputs: {valves: [true, false, true, false, false, false, true, false], force: f.y,
                   theta: [0.1, 0.2], sensor: [0, 0, 0, 0, 0, 0], monitor: nan.y, reset: pulse.active}}
log: {signals: [f.y, sup.valves, sup.tripped, sup.reason]}
)";
}  // namespace

TEST(GraphSafety, TripsOnTheTickTheForceLimitIsCrossedAndValvesGoSafe) {
  const auto r = run_yaml(ct::fill(kSafety, {{"reset_at", "5s"}, {"safe", "exhaust"}}));
  const auto& f = r.column("f.y");
  const auto& tripped = r.column("sup.tripped");
  std::size_t k = 0;
  while (f[k] <= 20.0) ++k;  // first sample above the limit
  EXPECT_EQ(tripped[k - 1], 0.0);
  EXPECT_EQ(tripped[k], 1.0);  // same tick
  EXPECT_EQ(r.column("sup.reason")[k], 2.0);
  // Before: the commands pass through; from the trip on: all exhaust (odd valves open).
  EXPECT_EQ(r.column("sup.valves[0]")[k - 1], 1.0);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(r.column("sup.valves[" + std::to_string(i) + "]")[k], i % 2 == 1 ? 1.0 : 0.0);
  // Latched after the force falls below the limit (t = 3 s) until the reset at 5 s.
  EXPECT_EQ(r.at("sup.tripped", 4.0), 1.0);
  EXPECT_EQ(r.at("sup.tripped", 4.999), 1.0);
  EXPECT_EQ(r.at("sup.tripped", 5.001), 0.0);
  EXPECT_EQ(r.at("sup.valves[0]", 5.5), 1.0);
  EXPECT_EQ(r.at("sup.reason", 5.5), 0.0);
  EXPECT_FALSE(r.result.faulted);
}

TEST(GraphSafety, ResetWhileForceIsAboveTheLimitDoesNotClearAndHoldClosesAll) {
  const auto r = run_yaml(ct::fill(kSafety, {{"reset_at", "2.2s"}, {"safe", "hold"}}));
  EXPECT_EQ(r.at("sup.tripped", 2.3), 1.0);  // the reset edge found F > 20 N
  EXPECT_EQ(r.at("sup.tripped", 5.5), 1.0);  // and a level does not re-arm it
  for (int i = 0; i < 8; ++i) EXPECT_EQ(r.at("sup.valves[" + std::to_string(i) + "]", 2.3), 0.0);
}

TEST(GraphSafety, RaiseFaultStopsTheRunWithTheReason) {
  std::string g = ct::fill(kSafety, {{"reset_at", "5s"}, {"safe", "exhaust"}});
  g.replace(g.find("safe_state: exhaust"), 19, "safe_state: exhaust, raise_fault: true");
  const auto r = run_yaml(g);
  EXPECT_TRUE(r.result.faulted);
  EXPECT_NE(r.result.reason.find("contact force above the limit"), std::string::npos) << r.result.reason;
  EXPECT_NEAR(r.t.back(), 2.0, 0.01);
}
