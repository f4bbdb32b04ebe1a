// Graph-level tests for users: every expectation kind passing on step.yaml
// and failing, with its measured value, on the graph made to break it; located errors
// for bad test files; golden logs failing on one ulp; matrix cases. The numbers are the
// step response of a first-order low-pass, y = 1 − exp(−(t − 0.5 s)/τ); signal_stats (the
// measures shared with pneuma reproduce) on hand-made samples.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "graphtest.hpp"
#include "pneuma/analysis/signal_stats.hpp"

namespace fs = std::filesystem;
using namespace pneuma::graphtest;

namespace {

const std::string kDir = std::string(PNEUMA_SOURCE_DIR) + "/tests/graphtest/files/";

std::vector<CaseResult> run_file(const std::string& path, bool update = false) {
  pneuma::Diagnostics d;
  auto cases = read_test_file(path, d);
  EXPECT_TRUE(d.empty()) << d.str();
  std::vector<CaseResult> out;
  for (const auto& c : cases) out.push_back(run_case(c, update));
  return out;
}

// The scratch test file of the running test: one per test, since ctest runs the tests
// of this file side by side (a shared name let two of them overwrite each other's file).
std::string bad_file() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return (fs::temp_directory_path() /
          ("pneuma_graphtest_bad_" + std::string(info ? info->name() : "none") + "_" + std::to_string(::getpid()) + ".yaml"))
      .string();
}

// The errors of a test file on step.yaml (`graph` false: the text names its own graph).
std::string errors_of(const std::string& text, bool graph = true) {
  const fs::path f = bad_file();
  std::ofstream(f) << (graph ? "graph: " + kDir + "step.yaml\n" : std::string()) << text;
  pneuma::Diagnostics d;
  auto cases = read_test_file(f.string(), d);
  std::string all = d.str();
  if (d.empty())
    for (const auto& c : cases) all += run_case(c, false).error;
  fs::remove(f);
  return all;
}

}  // namespace

TEST(GraphTest, EveryKindPassesOnTheGoodGraph) {
  const auto r = run_file(kDir + "step_pass.yaml");
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].error, "");
  ASSERT_EQ(r[0].outcomes.size(), 10u);
  for (const auto& o : r[0].outcomes) EXPECT_TRUE(o.pass) << o.what << " = " << o.measured;
  // min over [0.6 s, 2 s] is y(0.6 s) = 1 − e^−1; settle: τ ln 20 = 0.2996 s, the first 1 ms sample 0.300 s
  EXPECT_EQ(r[0].outcomes[1].measured, num(1.0 - std::exp(-1.0)));
  EXPECT_EQ(r[0].outcomes[5].measured, "0.3 s");
  EXPECT_EQ(r[0].outcomes[9].measured, "swapped at 1 s");
}

TEST(GraphTest, EveryKindFailsWithItsMeasuredValue) {
  const auto r = run_file(kDir + "step_fail.yaml");
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].error, "");
  const auto& o = r[0].outcomes;
  ASSERT_EQ(o.size(), 10u);
  for (std::size_t i = 0; i < o.size(); ++i)
    if (i != 7) {
      EXPECT_FALSE(o[i].pass) << o[i].what;
    }
  EXPECT_TRUE(o[7].pass);  // no_fault holds on this graph (step_fault.yaml breaks it)
  EXPECT_EQ(o[1].measured, num(1.0 - std::exp(-0.1 / 0.3)));  // τ = 300 ms at 0.6 s
  EXPECT_EQ(o[2].measured, "0.9");                            // the widened saturation
  EXPECT_EQ(o[4].measured, "0.4");                            // 0.9 against 0.5 while saturated
  EXPECT_EQ(o[5].measured, "0.899 s");                        // 0.3 s · ln 20 = 0.8987 s
  EXPECT_EQ(o[6].measured, "tripped at 1.191 s");             // 0.5 + 0.3 ln 10 = 1.1908 s
  EXPECT_EQ(o[8].measured, "never tripped");
  EXPECT_EQ(o[9].measured, "no swap");
  EXPECT_EQ(o[0].loc.line, 6);
  EXPECT_EQ(o[0].loc.col, 6);
}

TEST(GraphTest, NoFaultFailsOnAFaultingGraph) {
  const auto r = run_file(kDir + "step_fault.yaml");
  ASSERT_EQ(r.size(), 1u);
  ASSERT_FALSE(r[0].outcomes[0].pass);
  EXPECT_NE(r[0].outcomes[0].measured.find("NaN or infinity on g.y"), std::string::npos) << r[0].outcomes[0].measured;
  EXPECT_FALSE(r[0].outcomes[1].pass);  // the run stopped at 0.501 s, before the swap at 1 s
}

TEST(GraphTest, BadFilesGetLocatedErrors) {
  const std::string f = bad_file();
  EXPECT_NE(errors_of("expect:\n  - {max: f.nosuch, below: 1}\n").find(f + ":3:11: error: unknown signal 'f.nosuch'"),
            std::string::npos);
  EXPECT_NE(
      errors_of("expect:\n  - {maximum: f.y, below: 1}\n").find(f + ":3:6: error: unknown expectation kind 'maximum'"),
      std::string::npos);
  EXPECT_NE(errors_of("expect:\n  - {min: f.y, window: [0s, 3s], above: 0}\n")
                .find(f + ":3:24: error: window ends at 3 s, after the run (2 s)"),
            std::string::npos);
  EXPECT_NE(errors_of("expect:\n  - {rms_error: [f.y, 1], while: f.y, below: 1}\n")
                .find(f + ":3:34: error: signal 'f.y' is not a bool"),
            std::string::npos);
  EXPECT_NE(errors_of("expect:\n  - {max: f.y}\n").find(f + ":3:6: error: 'max' expectation needs a bound"),
            std::string::npos);
  EXPECT_NE(errors_of("expect:\n  - {max: f.y, below: 1, bellow: 2}\n").find(f + ":3:26: error: unknown key 'bellow'"),
            std::string::npos);
  EXPECT_NE(errors_of("set: [lim.upper=1, nosuch.x=1]\nexpect:\n  - {no_fault: true}\n")
                .find(f + ":2:20: error: --set 'nosuch.x=1': no block named 'nosuch'"),
            std::string::npos);
  EXPECT_NE(
      errors_of("matrix: {f.tau: [100ms, fast]}\nexpect:\n  - {no_fault: true}\n").find(f + ":2:25: error: block 'f'"),
      std::string::npos);
  EXPECT_NE(
      errors_of("graph: nothere.yaml\nexpect:\n  - {no_fault: true}\n", false).find(f + ":1:8: error: no graph file"),
      std::string::npos);
  EXPECT_NE(
      errors_of(
          "expect:\n  - {no_fault: true}\ngolden: {file: g.csv, signals: [f.nosuch], tolerance: {u.y: {abs: 1}}}\n")
          .find(f + ":4:33: error: unknown signal 'f.nosuch' in 'golden.signals'"),
      std::string::npos);
  EXPECT_NE(errors_of("expect: []\n").find(f + ":2:9: error: a test file needs 'expect:'"), std::string::npos);
}

TEST(GraphTest, NegativeWindowsDurationsBandsAndTolerancesAreRefusedWhereWritten) {
  const std::string f = bad_file();
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {"expect:\n  - {max: f.y, window: [-1s, 0.5s], below: 2}\n", ":3:25: error: 'window' must not be negative, found '-1s'"},
      {"duration: -1s\nexpect:\n  - {no_fault: true}\n", ":2:11: error: 'duration' must be positive, found '-1s'"},
      {"duration: 0s\nexpect:\n  - {no_fault: true}\n", ":2:11: error: 'duration' must be positive, found '0s'"},
      {"expect:\n  - {settle: f.y, target: 1, band: -1, hold: 0.1s, within: 1s}\n",
       ":3:36: error: 'band' must not be negative, found '-1'"},
      {"expect:\n  - {settle: f.y, target: 1, band: 0.1, hold: -1s, within: 1s}\n",
       ":3:47: error: 'hold' must not be negative, found '-1s'"},
      {"expect:\n  - {no_fault: true}\ngolden: {file: g.csv, tolerance: {f.y: {abs: -1}}}\n",
       ":4:46: error: 'abs' must not be negative, found '-1'"},
      {"expect:\n  - {no_fault: true}\ngolden: {file: g.csv, tolerance: {f.y: {rel: -1e-9}}}\n",
       ":4:46: error: 'rel' must not be negative, found '-1e-9'"},
      // what the run would keep in memory is counted before it starts: 10^13 ticks
      {"duration: 10000000s\nexpect:\n  - {max: f.y, below: 2}\n",
       ":2:11: error: 'duration': a run of 10000000000 ticks logging"},
  };
  for (const auto& c : cases) {
    const std::string e = errors_of(c.text);
    EXPECT_NE(e.find(f + c.expect), std::string::npos) << c.text << "\n" << e;
  }
}

// The test file as a graph: include + block overrides and a block added beside expect:.
TEST(GraphTest, ATestFileThatIsAGraphIncludesAndOverrides) {
  const auto r = run_file(kDir + "step_graph.yaml");
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].error, "");
  ASSERT_EQ(r[0].outcomes.size(), 3u);
  for (const auto& o : r[0].outcomes) EXPECT_TRUE(o.pass) << o.what << " = " << o.measured;
  EXPECT_EQ(r[0].outcomes[0].measured, "0.899 s");                        // tau overridden to 300 ms: 0.3 ln 20
  EXPECT_EQ(r[0].outcomes[1].measured, num(2.0 * std::exp(-1.4 / 0.3)));  // 2 − h at 1.9 s
  // h = 2 f at the last sample, 1.999 s: 2 (1 - e^(-1.499/0.3)), the added block on the overridden filter
  EXPECT_EQ(r[0].outcomes[2].measured, num(2.0 * (1.0 - std::exp(-1.499 / 0.3))));
  const std::string f = bad_file();
  const std::string inc = "include: [" + kDir + "step.yaml]\n";
  // an unknown key is still one (core's loader checks the graph's keys and the test's)
  EXPECT_NE(errors_of(inc + "expectt:\n  - {no_fault: true}\nexpect:\n  - {no_fault: true}\n", false)
                .find(f + ":2:1: error: unknown key 'expectt' in the graph"),
            std::string::npos)
      << errors_of(inc + "expectt: []\nexpect:\n  - {no_fault: true}\n", false);
  EXPECT_NE(errors_of(inc + "blocks: {h: {type: basic.gain, params: {kk: 2}, inputs: {u: f.y}}}\n"
                            "expect:\n  - {no_fault: true}\n",
                      false)
                .find(f + ":2:41: error: block 'h' (basic.gain) has no parameter 'kk'"),
            std::string::npos);
  EXPECT_NE(errors_of(inc + "graph: step.yaml\nexpect:\n  - {no_fault: true}\n", false)
                .find(f + ":2:8: error: a test file names its graph"),
            std::string::npos);
}

TEST(GraphTest, GoldenLogFailsOnOneUlpAndPassesAfterUpdate) {
  const fs::path dir = fs::temp_directory_path() / "pneuma_graphtest_golden";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = (dir / "g.yaml").string();
  std::ofstream(file) << "graph: " << kDir
                      << "step.yaml\nduration: 1s\ngolden: {file: golden/step.csv, signals: [f.y, g.y]}\n"
                      << "expect:\n  - {no_fault: true}\n";
  auto r = run_file(file);
  ASSERT_EQ(r[0].outcomes.size(), 2u);
  EXPECT_FALSE(r[0].outcomes[1].pass);  // no golden yet
  r = run_file(file, true);
  EXPECT_EQ(r[0].golden_written, (dir / "golden/step.csv").string());
  r = run_file(file);
  EXPECT_TRUE(r[0].outcomes[1].pass) << r[0].outcomes[1].measured;
  // one ulp on one sample of f.y (row of t = 0.7 s)
  std::ifstream in(dir / "golden/step.csv");
  std::stringstream out;
  std::string line;
  double old_v = 0, new_v = 0;
  while (std::getline(in, line)) {
    if (line.rfind("0.7,", 0) == 0) {
      const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
      old_v = std::stod(line.substr(c1 + 1, c2 - c1 - 1));
      new_v = std::nextafter(old_v, 2.0);
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", new_v);
      line = line.substr(0, c1 + 1) + buf + line.substr(c2);
    }
    out << line << "\n";
  }
  in.close();
  ASSERT_NE(old_v, 0.0) << "no row at t = 0.7 s";
  std::ofstream(dir / "golden/step.csv") << out.str();
  r = run_file(file);
  EXPECT_FALSE(r[0].outcomes[1].pass);
  EXPECT_NE(r[0].outcomes[1].measured.find("f.y differs at t = 0.7 s"), std::string::npos) << r[0].outcomes[1].measured;
  // a tolerance on that column accepts it
  std::ofstream(file) << "graph: " << kDir << "step.yaml\nduration: 1s\n"
                      << "golden: {file: golden/step.csv, signals: [f.y, g.y], tolerance: {f.y: {abs: 1e-12}}}\n"
                      << "expect:\n  - {no_fault: true}\n";
  r = run_file(file);
  EXPECT_TRUE(r[0].outcomes[1].pass) << r[0].outcomes[1].measured;
  // and --update-golden makes the exact comparison pass again
  std::ofstream(file) << "graph: " << kDir
                      << "step.yaml\nduration: 1s\ngolden: {file: golden/step.csv, signals: [f.y, g.y]}\n"
                      << "expect:\n  - {no_fault: true}\n";
  EXPECT_FALSE(run_file(file)[0].outcomes[1].pass);
  run_file(file, true);
  EXPECT_TRUE(run_file(file)[0].outcomes[1].pass);
}

TEST(GraphTest, MatrixExpandsIntoNamedCases) {
  const fs::path f = fs::temp_directory_path() / "pneuma_graphtest_matrix.yaml";
  std::ofstream(f)
      << "graph: " << kDir << "step.yaml\nmatrix: {f.tau: [100ms, 300ms], u.final: [1, 2]}\n"
      << "expect:\n  - {settle: f.y, window: [0.5s, 2s], target: 1, band: 0.05, hold: 0.2s, within: 0.5s}\n";
  const auto r = run_file(f.string());
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].tc.name, "pneuma_graphtest_matrix[f.tau=100ms,u.final=1]");
  EXPECT_EQ(r[3].tc.name, "pneuma_graphtest_matrix[f.tau=300ms,u.final=2]");
  EXPECT_EQ(r[0].outcomes[0].measured, "0.3 s");
  EXPECT_TRUE(r[0].outcomes[0].pass);
  EXPECT_EQ(r[2].outcomes[0].measured, "0.899 s");
  EXPECT_FALSE(r[2].outcomes[0].pass);
  // final 2 settles into 1 ± 0.05 never (it passes through)
  EXPECT_EQ(r[1].outcomes[0].measured, "never");
}

// Each case holds its own copy of the expectations: a matrix is bounded by what its cases
// hold in all, not only by their count (10 000 cases of 30 expectations are refused before
// they are made).
TEST(GraphTest, AMatrixIsBoundedByWhatItsCasesHoldNotOnlyByTheirCount) {
  std::string values;
  for (int i = 0; i < 100; ++i) values += (i ? ", " : "") + std::to_string(i);
  std::string text = "matrix: {u.final: [" + values + "], u.initial: [" + values + "]}\nexpect:\n";
  for (int i = 0; i < 30; ++i) text += "  - {no_fault: true}\n";
  const std::string f = bad_file();
  const std::string e = errors_of(text);
  EXPECT_NE(e.find(f + ":2:9: error: 'matrix' expands to 10000 cases of 33 expectations and overrides each, more than "
                       "50000 in all; split the test file"),
            std::string::npos)
      << e;
}

TEST(SignalStats, ErrorOverAMaskAndSettleIndex) {
  using namespace pneuma::stats;
  const std::vector<double> x{1, 2, 4, std::nan("")}, ref{1, 1, 1, 1};
  auto e = error_stats(x, ref, 0.0, {true, true, true, false});
  EXPECT_EQ(e.count, 3u);
  EXPECT_DOUBLE_EQ(e.max, 3.0);
  EXPECT_DOUBLE_EQ(e.rms, std::sqrt((0.0 + 1.0 + 9.0) / 3.0));
  e = error_stats(x, {}, 1.0, {});  // all samples, a constant: the NaN is an infinite error
  EXPECT_EQ(e.count, 4u);
  EXPECT_TRUE(std::isinf(e.max));
  e = error_stats(x, ref, 0.0, {false, false, false, false});
  EXPECT_EQ(e.count, 0u);
  EXPECT_TRUE(std::isnan(e.rms));
  // settle into 1 ± 0.1 held 0.2 s: in band from index 3 (t = 0.3 s) on, with a dip at index 1
  const std::vector<double> t{0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, y{1.05, 1.5, 0.5, 1.0, 1.02, 0.95, 1.0};
  EXPECT_EQ(settle_index(t, y, 1.0, 0.1, 0.2, 0, t.size()), 3u);
  EXPECT_EQ(settle_index(t, y, 1.0, 0.1, 0.2, 0, 5), npos);  // the window ends before the hold
  EXPECT_EQ(settle_index(t, y, 1.0, 0.01, 0.2, 0, t.size()), npos);
}
