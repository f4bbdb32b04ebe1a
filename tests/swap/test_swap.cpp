// Scheduled hot-swaps: state handed over, no missed tick, bumpless controller change,
// incompatible swaps refused, a rebuilt library really running, refusal during a trip.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstring>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "graph_fixture.hpp"
#include "alloc_counter.hpp"
#include "swap_checks.hpp"
#include "pneuma/runtime/swap.hpp"

namespace fs = std::filesystem;
using namespace pneuma;

namespace {

const std::string kV1 = std::string(PNEUMA_SWAP_PLUGIN_DIR) + "/v1";
const std::string kV2 = std::string(PNEUMA_SWAP_PLUGIN_DIR) + "/v2";

void expect_every_tick(const pneuma::testing::Run& run, double tick_s) {
  for (std::size_t i = 1; i < run.t.size(); ++i)
    ASSERT_NEAR(run.t[i] - run.t[i - 1], tick_s, 1e-12) << "missed tick after t = " << run.t[i - 1];
}

TEST(Swap, SameTypeWithNewParamsKeepsTheStateAndEveryTick) {
  auto run = pneuma::testing::run_yaml(R"(
tick: 1ms
blocks:
  u: {type: basic.step, params: {final: 1}}
  f: {type: basic.lowpass, params: {tau: 10ms}, inputs: {u: u.y}}
swaps:
  - {at: 50ms, block: f, params: {tau: 100ms}}
)",
                                       0.1);
  ASSERT_EQ(run.t.size(), 100u);
  expect_every_tick(run, 1e-3);
  const auto& y = run.column("f.y");
  const double a1 = std::exp(-0.1), a2 = std::exp(-0.01);
  EXPECT_NEAR(y[50], 1.0 - std::pow(a1, 50), 1e-12);  // the swap tick outputs the handed-over state
  EXPECT_NEAR(y[51], a2 * y[50] + (1 - a2), 1e-12);   // then the new time constant
  EXPECT_NEAR(y[99], 1.0 - (1.0 - y[50]) * std::pow(a2, 49), 1e-12);
  ASSERT_EQ(run.result.events.size(), 1u);
  EXPECT_EQ(run.result.events[0].kind, "swap");
  EXPECT_EQ(run.result.events[0].tick, 50);
  EXPECT_EQ(run.result.events[0].block, "f");
  EXPECT_NE(run.result.events[0].detail.find("from basic.lowpass (basic 1.0.0) to basic.lowpass"), std::string::npos);
}

// State entries keep their kind: an integer counter and a flag are handed over as
// themselves (not through doubles), and an entry of another kind is not copied.
TEST(Swap, IntegerAndFlagStateAreHandedOverAsThemselves) {
  pneuma::LoadOptions lo;
  lo.plugin_paths = {PNEUMA_TEST_PLUGIN_DIR};
  auto run = pneuma::testing::run_yaml(R"(
tick: 1ms
blocks:
  u: {type: basic.step, params: {time: 10ms, final: 1}}
  n: {type: test.tally, inputs: {u: u.y}}
swaps:
  - {at: 50ms, block: n, params: {step: 1000}}
log: {signals: [n.count, n.latched]}
)",
                                       0.1, lo);
  const auto& count = run.column("n.count");
  const auto& latched = run.column("n.latched");
  EXPECT_EQ(count[50], 50.0);         // the swap tick outputs the handed-over counter
  EXPECT_EQ(count[51], 1050.0);       // then counts by the new step from it
  EXPECT_EQ(count[99], 50.0 + 49 * 1000.0);
  EXPECT_EQ(latched[50], 1.0);        // the latch (set at 10 ms) survives the swap
  EXPECT_EQ(latched[9], 0.0);
}

TEST(Swap, ConventionalToHammersteinInContactIsBumpless) {
  // configs/control/servo_conventional.yaml with a scheduled swap at t = 3 s (in contact from about 0.87 s)
  const std::string text = R"(
include: [)" + std::string(PNEUMA_SOURCE_DIR) + R"(/configs/control/servo_conventional.yaml]
duration: 4s
swaps:
  - at: 0.9s
    block: imp
    type: impedance.hammerstein
    params: {mode: working, length_unit: mm, K_d: 10N/mm, C_d: 0.06N*s/mm, M_d: 1e-4N*s^2/mm}
)";
  const fs::path file = fs::temp_directory_path() / "pneuma_swap_conv_ha.yaml";
  std::ofstream(file) << text;
  auto run = pneuma::testing::run_file(file.string());
  ASSERT_FALSE(run.result.faulted) << run.result.reason;
  expect_every_tick(run, 1e-3);
  const auto& f = run.column("servo.force");
  const auto& dx = run.column("imp.dx");
  const std::size_t k = 900;
  ASSERT_GT(f.size(), k + 500);
  ASSERT_EQ(run.column("judge.contact")[k], 1.0);  // the swap happens in contact
  ASSERT_LT(f[k], 2.5);                            // before the force has settled
  pneuma::testing::expect_bumpless(f, dx, k);
  EXPECT_NEAR(f[k + 400], 3.0, 0.05);  // and the HA controller holds F_r afterwards
}

TEST(Swap, IncompatibleBlockIsRefusedNamingTheMismatch) {
  const auto d = pneuma::testing::check_yaml(R"(
tick: 1ms
blocks:
  u: {type: basic.step}
  f: {type: basic.lowpass, inputs: {u: u.y}}
swaps:
  - {at: 5ms, block: f, type: basic.saturation}
  - {at: 6ms, block: f, type: basic.constant}
  - {at: 7ms, block: nosuch, type: basic.gain}
)");
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].loc.line, 7);
  EXPECT_NE(d[0].message.find("swap of 'f' to basic.saturation refused: the new block does not use update()"),
            std::string::npos) << d[0].message;
  EXPECT_NE(d[1].message.find("refused: "), std::string::npos) << d[1].message;
  EXPECT_NE(d[2].message.find("no block named 'nosuch'"), std::string::npos) << d[2].message;
}

TEST(Swap, GainToSaturationWithAnExtraOutputIsAccepted) {
  auto run = pneuma::testing::run_yaml(R"(
tick: 1ms
blocks:
  u: {type: basic.ramp, params: {slope: 100}}
  g: {type: basic.gain, params: {k: 1}, inputs: {u: u.y}}
swaps:
  - {at: 10ms, block: g, type: basic.saturation, params: {lower: 0, upper: 0.5}}
log: {signals: [g.y]}
)",
                                       0.02);
  EXPECT_DOUBLE_EQ(run.column("g.y")[9], 0.9);
  EXPECT_DOUBLE_EQ(run.column("g.y")[10], 0.5);
}

std::string scale_graph(const std::string& swap) {
  return "tick: 1ms\nplugin_paths: [" + kV1 +
         "]\nblocks:\n  u: {type: basic.constant, params: {value: [1.5]}}\n  s: {type: swapver.scale, inputs: {u: u.y}}\n" +
         swap;
}

TEST(Swap, RebuiltLibraryFromAnotherFileReallyRunsTheNewCode) {
  auto run = pneuma::testing::run_yaml(
      scale_graph("swaps:\n  - {at: 10ms, block: s, library: " + kV2 + "/pneuma_swapver.so}\n"), 0.02);
  EXPECT_DOUBLE_EQ(run.column("s.y")[9], 3.0);    // v1: 2·u
  EXPECT_DOUBLE_EQ(run.column("s.y")[10], 4.5);   // v2: 3·u, the same file name rebuilt
  EXPECT_DOUBLE_EQ(run.column("s.count")[10], 11.0);  // the state came along
  ASSERT_EQ(run.result.events.size(), 1u);
  EXPECT_NE(run.result.events[0].detail.find("from swapver.scale (swapver v2) to swapver.scale (swapver v3)"),
            std::string::npos) << run.result.events[0].detail;
}

TEST(Swap, RetiringUnloadsTheOldLibraryAndLeavesNoCopyBehind) {
  auto g = pneuma::testing::load_yaml(scale_graph(""));
  g->activate();
  for (int i = 0; i < 5; ++i) g->tick();
  Diagnostics d;
  auto plan = g->prepare_swap("s", "", YNode{}, kV2 + "/pneuma_swapver.so", {}, d);
  ASSERT_TRUE(plan) << d.str();
  ASSERT_TRUE(g->commit_swap(*plan));
  g->retire(std::move(plan));
  g->tick();
  void* h = dlopen((kV1 + "/pneuma_swapver.so").c_str(), RTLD_NOW | RTLD_NOLOAD);
  EXPECT_EQ(h, nullptr) << "v1 is still loaded";
  if (h) dlclose(h);
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
    EXPECT_EQ(e.path().filename().string().find("pneuma-" + std::to_string(::getpid()) + "-"), std::string::npos)
        << e.path();
  std::string why;
  EXPECT_EQ(*static_cast<const double*>((*g->signals("s.y", why))[0].ptr), 4.5);
}

TEST(Swap, FailedPrepareLeavesTheRunningBlock) {
  auto g = pneuma::testing::load_yaml(scale_graph(""));
  g->activate();
  g->tick();
  Diagnostics d;
  EXPECT_FALSE(g->prepare_swap("s", "", YNode{}, "/nonexistent/pneuma_swapver.so", {}, d));
  EXPECT_NE(d.str().find("cannot read library file '/nonexistent/pneuma_swapver.so': No such file or directory"), std::string::npos)
      << d.str();
  EXPECT_FALSE(g->prepare_swap("s", "swapver.nosuch", YNode{}, "", {}, d));
  EXPECT_NE(d.str().find("has no type 'nosuch'"), std::string::npos) << d.str();
  g->tick();
  std::string why;
  EXPECT_EQ(*static_cast<const double*>((*g->signals("s.y", why))[0].ptr), 3.0);
}

TEST(Swap, APlanNeverCommittedGivesBackTheSpareOutputsItTook) {
  // gain -> saturation adds the output 'active': a spare boolean of the 64 the graph keeps.
  // d -> saturation adds it too, and is then refused: a saturation reads its input within
  // the tick, and d's source g runs after d.
  auto g = pneuma::testing::load_yaml(R"(
tick: 1ms
blocks:
  d: {type: basic.delay, inputs: {u: g.y}}
  g: {type: basic.gain, inputs: {u: d.y}}
)");
  for (int i = 0; i < 3 * static_cast<int>(Graph::kSpareOther); ++i) {
    Diagnostics d;
    auto plan = g->prepare_swap("g", "basic.saturation", YNode{}, "", {}, d);
    ASSERT_TRUE(plan) << "attempt " << i << ": " << d.str();
    g->retire(std::move(plan));  // refused at the boundary, or given up on: never committed
    EXPECT_FALSE(g->prepare_swap("d", "basic.saturation", YNode{}, "", {}, d));
    ASSERT_NE(d.str().find("the schedule would change"), std::string::npos) << "attempt " << i << ": " << d.str();
  }
  Diagnostics d;
  auto plan = g->prepare_swap("g", "basic.saturation", YNode{}, "", {}, d);
  ASSERT_TRUE(plan) << d.str();
  g->activate();
  ASSERT_TRUE(g->commit_swap(*plan));
  g->retire(std::move(plan));
  g->tick();
  std::string why;
  EXPECT_TRUE(g->signals("g.active", why)) << why;
}

TEST(Swap, RefusedDuringASafetyTrip) {
  auto run = pneuma::testing::run_yaml(
      scale_graph("  trip: {type: swapver.tripper, params: {at: 5}}\nswaps:\n  - {at: 10ms, block: s, library: " + kV2 +
                  "/pneuma_swapver.so}\n"),
      0.02);
  EXPECT_DOUBLE_EQ(run.column("s.y")[15], 3.0);  // still v1
  ASSERT_EQ(run.result.events.size(), 1u);
  EXPECT_EQ(run.result.events[0].kind, "swap-refused");
  EXPECT_NE(run.result.events[0].detail.find("safety trip"), std::string::npos) << run.result.events[0].detail;
}

}  // namespace

// What the stepping thread does with a live swap: warm the plan in the slack after a tick
// (ControlServer::after_tick), commit at the boundary, tick. None of it allocates, and the
// warming changes nothing: the log is the same to the bit with and without it.
TEST(Swap, WarmCommitAndTickAllocateNothingAndWarmingChangesNothing) {
  auto warmed = pneuma::testing::servo_in_contact();
  auto plain = pneuma::testing::servo_in_contact();
  YNode none;
  none.type = YNode::Type::map;
  Diagnostics d;
  auto pw = warmed->prepare_swap("imp", "impedance.hammerstein", none, "", {}, d);
  auto pp = plain->prepare_swap("imp", "impedance.hammerstein", none, "", {}, d);
  ASSERT_TRUE(pw && pp) << d.str();
  ASSERT_FALSE(pw->copies.empty() && pw->incoming.block->state_entries().empty());
  pneuma::testing::count_allocations(true);
  warm_swap(*pw);
  ASSERT_TRUE(warmed->commit_swap(*pw));
  warmed->tick();
  pneuma::testing::count_allocations(false);
  EXPECT_EQ(pneuma::testing::allocations(), 0);
  ASSERT_TRUE(plain->commit_swap(*pp));
  plain->tick();
  for (int i = 0; i < 500; ++i) {
    warmed->tick();
    plain->tick();
  }
  const auto& bw = warmed->blocks();
  const auto& bp = plain->blocks();
  ASSERT_EQ(bw.size(), bp.size());
  for (std::size_t b = 0; b < bw.size(); ++b)
    for (std::size_t k = 0; k < bw[b].block->state_entries().size(); ++k) {
      const auto& e = bw[b].block->state_entries()[k];
      const auto& f = bp[b].block->state_entries().at(k);
      EXPECT_EQ(std::memcmp(e.data, f.data, e.bytes()), 0) << bw[b].name << "." << e.name;
    }
  warmed->retire(std::move(pw));
  plain->retire(std::move(pp));
}

namespace {

// commit_swap exchanges the running record and the plan's member by member (no std::swap
// of the whole record): after it the graph's record is the new instance's in every field
// that can differ, the plan holds the old one for retire, and what is the same block's
// (name, place, schedule position, rate) is untouched.
TEST(Swap, CommitExchangesEveryFieldOfTheRecordThatCanDiffer) {
  auto g = pneuma::testing::load_yaml(
      "tick: 1ms\nblocks:\n  u: {type: basic.ramp, params: {slope: 100}}\n  g: {type: basic.gain, params: {k: 2}, inputs: {u: u.y}}\n");
  g->activate();
  g->tick();
  YNode params;
  params.type = YNode::Type::map;
  auto& lo = params.at_or_insert("lower", {});
  lo.type = YNode::Type::scalar;
  lo.scalar = "0.25";
  Diagnostics d;
  auto plan = g->prepare_swap("g", "basic.saturation", params, "", {}, d);
  ASSERT_TRUE(plan) << d.str();
  const BlockInstance& running = *g->find_block("g");
  const Block* new_block = plan->incoming.block.get();
  const Block* old_block = running.block.get();
  const std::size_t new_size = plan->incoming.object_size, old_size = running.object_size;
  const auto* new_lib = plan->incoming.library;
  const std::string name = running.name;
  const int order = running.order;
  const auto line = running.loc.line;
  const std::size_t new_outputs = plan->incoming.outputs.size(), old_outputs = running.outputs.size();
  const std::size_t new_params = plan->incoming.params.size(), old_params = running.params.size();
  const std::size_t new_relations = plan->incoming.relations.size();
  const void* new_first_input = plan->incoming.inputs.at(0).port;
  ASSERT_NE(new_block, old_block);
  ASSERT_NE(new_outputs, old_outputs);  // saturation has 'active' besides 'y'
  ASSERT_NE(new_params, old_params);
  ASSERT_NE(new_size, 0u);
  ASSERT_TRUE(g->commit_swap(*plan));
  const BlockInstance& now = *g->find_block("g");
  EXPECT_EQ(now.block.get(), new_block);
  EXPECT_EQ(now.object_size, new_size);
  EXPECT_EQ(now.type, "basic.saturation");
  EXPECT_EQ(now.library, new_lib);
  EXPECT_EQ(now.outputs.size(), new_outputs);
  EXPECT_EQ(now.params.size(), new_params);
  EXPECT_EQ(now.relations.size(), new_relations);
  EXPECT_EQ(now.inputs.at(0).port, new_first_input);
  ASSERT_NE(now.param_values.find("lower"), nullptr);
  EXPECT_EQ(now.param_values.find("lower")->scalar, "0.25");
  EXPECT_EQ(now.name, name);
  EXPECT_EQ(now.order, order);
  EXPECT_EQ(now.loc.line, line);
  // the plan holds the old record
  EXPECT_EQ(plan->incoming.block.get(), old_block);
  EXPECT_EQ(plan->incoming.object_size, old_size);
  EXPECT_EQ(plan->incoming.type, "basic.gain");
  EXPECT_EQ(plan->incoming.outputs.size(), old_outputs);
  EXPECT_EQ(plan->incoming.params.size(), old_params);
  EXPECT_NE(plan->incoming.param_values.find("k"), nullptr);
  g->tick();  // the new block runs: u = 0.1 is below its lower limit
  std::string why;
  EXPECT_DOUBLE_EQ((*g->signals("g.y", why))[0].read(), 0.25) << why;
  EXPECT_EQ((*g->signals("g.active", why))[0].read(), 1.0) << why;
  g->retire(std::move(plan));
}

}  // namespace
