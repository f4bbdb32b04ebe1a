// BlockHarness: one block from its plugin, configured from a map, inputs fixed by hand,
// stepped tick by tick; its errors are the graph's, at the line of the call.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "graph_fixture.hpp"
#include "pneuma/testing/block_harness.hpp"

using pneuma::BlockHarness;
using pneuma::GraphError;

namespace {

BlockHarness::Options opts(BlockHarness::Options o = {}) {
  o.plugin_paths = {PNEUMA_TEST_PLUGIN_DIR, PNEUMA_PLUGIN_DIR};
  return o;
}

// The text of the error that `f` throws (fails the test when it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const GraphError& e) {
    return e.diagnostics().list().empty() ? "" : e.diagnostics().str();
  }
  ADD_FAILURE() << "no GraphError";
  return "";
}

// The first message of a graph that makes the same mistake (located in the graph's text).
std::string graph_message(const std::string& yaml) {
  const auto d = pneuma::testing::check_yaml("tick: 1ms\nplugin_paths: [" + std::string(PNEUMA_TEST_PLUGIN_DIR) +
                                             "]\nblocks:\n" + yaml);
  return d.empty() ? "(graph loads)" : d.front().message;
}

}  // namespace

TEST(BlockHarness, GainFromAMapOfParameters) {
  BlockHarness h("basic.gain", {{"k", "2.5"}, {"size", "2"}}, opts());
  h.fix("u", {1.0, -4.0}).tick();
  EXPECT_EQ(h.output("y", 0), 2.5);
  EXPECT_EQ(h.output("y", 1), -10.0);
  EXPECT_EQ(h.outputs("y"), (std::vector<double>{2.5, -10.0}));
  h.fix("u", {2.0, 0.0}).tick();  // fixed again: the next tick sees the new value
  EXPECT_EQ(h.output("y", 0), 5.0);
}

TEST(BlockHarness, UnitsAsAGraphReadsThem) {
  // tau = 20ms is 0.02 s: one 1 ms update of the exact discretisation gives 1 − e^(−1/20).
  BlockHarness lp("basic.lowpass", {{"tau", "20ms"}}, opts());
  lp.fix("u", 1.0).tick();
  lp.step();
  EXPECT_NEAR(lp.output("y"), 1.0 - std::exp(-0.05), 1e-15);
  // A constant as text is converted to the port's unit: 2.5 cm into a port in mm is 25.
  BlockHarness mm("test.in_units", {{"in", "mm"}, {"out", "mm"}, {"size", "2"}}, opts());
  mm.fix("u", "[2.5cm, 0.1m]").tick();
  EXPECT_EQ(mm.outputs("y"), (std::vector<double>{25.0, 100.0}));
}

TEST(BlockHarness, StepThenUpdateSeparatesOutputFromState) {
  // basic.delay: y(k) = u(k−1), y(0) = initial; it reads u only in update().
  BlockHarness d("basic.delay", {{"initial", "-1"}}, opts());
  d.fix("u", 7.0);
  d.step();
  EXPECT_EQ(d.output("y"), -1.0);
  EXPECT_EQ(d.state("x")[0], -1.0);
  d.update();
  EXPECT_EQ(d.state("x")[0], 7.0);
  EXPECT_EQ(d.output("y"), -1.0);  // outputs change only in step()
  d.step();
  EXPECT_EQ(d.output("y"), 7.0);
  EXPECT_EQ(d.now().n, 1);
}

TEST(BlockHarness, TimeFollowsTheTickAndThePeriod) {
  BlockHarness h("test.misbehaves", {}, opts({.tick = "2ms", .period = "10ms"}));
  h.tick(3);
  EXPECT_EQ(h.output("y"), 10.0);  // the block saw n = 0, 5, 10 (base ticks)
  EXPECT_EQ(h.now().n, 15);
  EXPECT_DOUBLE_EQ(h.now().t, 0.030);
  const std::string e = error_of([] { BlockHarness b("test.misbehaves", {}, opts({.tick = "2ms", .period = "5ms"})); });
  EXPECT_NE(e.find("block 'dut': period 5 ms is not a positive whole multiple of the tick (2 ms)"), std::string::npos) << e;
}

TEST(BlockHarness, BoolInputsFaultsAndTheSafeState) {
  BlockHarness v("test.valve", {}, opts());
  v.fix("command", true).tick();
  EXPECT_EQ(v.output("open"), 1.0);
  v.enter_safe_state("test");
  EXPECT_EQ(v.output("open"), 0.0);

  BlockHarness m("test.misbehaves", {{"fault_at", "2"}}, opts());
  m.tick(2);
  EXPECT_EQ(m.fault(), nullptr);
  m.tick();
  ASSERT_NE(m.fault(), nullptr);
  EXPECT_STREQ(m.fault(), "NaN on input");
}

TEST(BlockHarness, NonFiniteValuesCanBeFixed) {
  // A graph refuses NaN as a constant; a test of a fault path needs it.
  BlockHarness h("basic.gain", {{"k", "3"}}, opts());
  h.fix("u", std::numeric_limits<double>::quiet_NaN()).tick();
  EXPECT_TRUE(std::isnan(h.output("y")));
}

TEST(BlockHarness, ConfigureErrorsAreTheGraphsAtTheCallingLine) {
  const int line = __LINE__ + 1;
  const std::string unknown = error_of([] { BlockHarness h("basic.gain", {{"kk", "2"}}, opts()); });
  EXPECT_NE(unknown.find("test_block_harness.cpp:" + std::to_string(line) + ":"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find(": error: " + graph_message("  dut: {type: basic.gain, params: {kk: 2}, inputs: {u: 0}}")),
            std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("has no parameter 'kk'; parameters: k, size"), std::string::npos) << unknown;

  // Out of range, a broken relation, a value in the wrong unit: the graph's words.
  for (const auto& kv : std::vector<std::pair<std::string, std::string>>{{"gain", "0"}, {"lo", "2m"}, {"mid", "3s"}}) {
    const std::string &key = kv.first, &value = kv.second;  // named, not bound: clang 14 captures no bindings
    const std::string e = error_of([&] { BlockHarness h("test.ordered", {{key, value}}, opts()); });
    const std::string g = graph_message("  dut: {type: test.ordered, params: {" + key + ": " + value + "}}");
    EXPECT_NE(e.find(g), std::string::npos) << e << "\nthe graph says: " << g;
  }
  EXPECT_NE(error_of([] { BlockHarness h("test.ordered", {{"gain", "0"}}, opts()); }).find("out of range (0, 1]"),
            std::string::npos);
}

TEST(BlockHarness, AFailingConfigurationThrowsTheBlocksReason) {
  const std::string fails = error_of([] { BlockHarness h("test.fails", {}, opts()); });
  EXPECT_NE(fails.find("block 'dut' (test.fails): deliberately refuses to configure: no valve calibration"),
            std::string::npos)
      << fails;
  const std::string throws = error_of([] { BlockHarness h("test.throws_in_configure", {}, opts()); });
  EXPECT_NE(throws.find("configure failed: calibration file not found"), std::string::npos) << throws;
  const std::string type = error_of([] { BlockHarness h("basic.gian", {}, opts()); });
  EXPECT_NE(type.find("unknown block type 'basic.gian'; known types: "), std::string::npos) << type;
  EXPECT_NE(type.find("basic.gain"), std::string::npos) << type;
}

TEST(BlockHarness, PortErrorsAreTheGraphs) {
  BlockHarness h("basic.saturation", {{"size", "2"}}, opts());
  // every input must be fixed before the first step: the graph's "not connected"
  const std::string unfixed = error_of([&] { h.step(); });
  EXPECT_NE(unfixed.find(graph_message("  dut: {type: basic.saturation, params: {size: 2}}")), std::string::npos)
      << unfixed;
  // wrong size, as the graph says it of a constant
  const std::string size = error_of([&] { h.fix("u", 1.0); });
  EXPECT_NE(size.find(graph_message("  dut: {type: basic.saturation, params: {size: 2}, inputs: {u: 1}}")),
            std::string::npos)
      << size;
  EXPECT_NE(error_of([&] { h.fix("u", "[1, 2, 3]"); }).find("needs 2 value(s), got 3"), std::string::npos);
  // unknown input and output
  const std::string input = error_of([&] { h.fix("v", {1.0, 2.0}); });
  EXPECT_NE(input.find(graph_message("  dut: {type: basic.saturation, params: {size: 2}, inputs: {u: [0, 0], v: 1}}")),
            std::string::npos)
      << input;
  const std::string output = error_of([&] { (void)h.output("z", 0); });
  EXPECT_NE(output.find("block 'dut' (basic.saturation) has no output 'z'; outputs: y (double[2]), active (bool)"),
            std::string::npos)
      << output;
  // types: a bool into a port of doubles, a vector read as a scalar
  EXPECT_NE(error_of([&] { h.fix("u", true); }).find("type mismatch: block 'dut': input 'u' is double[2] but the value is bool"),
            std::string::npos);
  h.fix("u", {3.0, -0.5}).tick();
  EXPECT_NE(error_of([&] { (void)h.output("y"); }).find("output 'y' is double[2]; read an element"), std::string::npos);
  EXPECT_NE(error_of([&] { (void)h.output("y", 2); }).find("index 2 is out of range for output 'y' (double[2])"),
            std::string::npos);
  EXPECT_EQ(h.outputs("y"), (std::vector<double>{1.0, -0.5}));
  EXPECT_EQ(h.output("active"), 1.0);
  // a refused constant leaves the value fixed before
  EXPECT_NE(error_of([&] { h.fix("u", "[abc, 2]"); }).find("input 'u'"), std::string::npos);
  h.tick();
  EXPECT_EQ(h.outputs("y"), (std::vector<double>{1.0, -0.5}));
}
