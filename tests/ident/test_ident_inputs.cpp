// Bad input is an error at its file, line and column; the filters and statistics match
// hand calculations.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "pneuma/base/csv_table.hpp"
#include "pneuma/ident/dataset.hpp"
#include "pneuma/ident/filters.hpp"
#include "pneuma/ident/statistics.hpp"

using namespace pneuma::ident;
using pneuma::CsvTable;
using pneuma::InputError;
using pneuma::parse_csv;

namespace {

std::string error_of(const std::string& csv, DataOptions o = {}) {
  if (o.channels.empty()) o.channels["x"] = {"a.x", 1.0, 0.0};
  try {
    make_experiment(parse_csv(csv, "log.csv", {.needed = needed_columns(o)}), o, 3);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(IdentCsv, ReadsPneumaLogsWithVectorColumns) {
  const CsvTable t = parse_csv("t,enc.theta[0],enc.theta[1]\n0,1,2\n0.001,3,4.5\n", "x.csv");
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("enc.theta[1]")[1], 4.5);
  EXPECT_EQ(t.lines[1], 3);
}

TEST(IdentCsv, BadInputIsLocated) {
  EXPECT_EQ(error_of("t,a.y\n0,1\n"), "log.csv:1:1: error: no column 'a.x' (columns: t, a.y)");
  EXPECT_EQ(error_of("t,a.x\n0,1\n0.001,nan\n"),
            "log.csv:3:2: error: 'nan' in column 'a.x' is not finite (NaN or inf)");
  EXPECT_EQ(error_of("t,a.x\n0,1\n0.001,1.5x\n"), "log.csv:3:2: error: '1.5x' in column 'a.x' is not a number");
  EXPECT_EQ(error_of("t,a.x\n0,1\n0.001\n"), "log.csv:3:1: error: too few fields: 1 of 2");
  EXPECT_EQ(error_of("t,a.x\n0,1\n0.002,2\n0.001,3\n"),
            "log.csv:4:1: error: time does not increase: 0.001 after 0.002 on line 3 (rows must be in strictly "
            "increasing time)");
  EXPECT_EQ(error_of("t,a.x\n0,1\n0.001,2\n0.0025,3\n0.0035,3\n"),
            "log.csv:4:1: error: irregular time step: 0.0015 s where the record steps 0.001 s (give a resampling "
            "period, --resample)");
  EXPECT_EQ(error_of("t,t\n0,1\n"), "log.csv:1:2: error: duplicate column 't'");
}

TEST(IdentCsv, TimeRangeAndResampling) {
  DataOptions o;
  o.channels["x"] = {"a.x", 2.0, 1.0};
  o.t_begin = 0.001;
  o.resample_s = 0.0005;
  const Experiment e = make_experiment(parse_csv("t,a.x\n0,0\n0.001,1\n0.0025,2.5\n0.003,3\n", "r.csv"), o, 3);
  ASSERT_EQ(e.size(), 5u);
  EXPECT_DOUBLE_EQ(e.t[1], 0.0015);
  EXPECT_DOUBLE_EQ(e.at("x")[1], 2.0 * 1.5 + 1.0);
  o.t_begin = 0.0029;
  o.resample_s = 0.0;
  const std::regex few("r.csv: error: the time range .* holds 1 samples; at least 3 are needed");
  try {
    make_experiment(parse_csv("t,a.x\n0,0\n0.001,1\n0.002,2\n0.003,3\n", "r.csv"), o, 3);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(std::regex_match(std::string(e.what()), few)) << e.what();
  }
}

TEST(IdentCsv, ResamplingFarBelowTheRecordsStepIsRefusedBeforeAnyAllocation) {
  DataOptions o;
  o.channels["x"] = {"a.x", 1.0, 0.0};
  const std::string csv = "t,a.x\n0,0\n0.001,1\n0.002,2\n";
  o.resample_s = 1e-9;  // two million samples of three
  EXPECT_EQ(error_of(csv, o),
            "log.csv: error: resampling at 1e-09 s gives 2e+06 samples of 3; at most 3000 (1000 per sample of the "
            "record): give a longer period");
  o.resample_s = 1e-300;  // more than a size_t counts
  EXPECT_NE(error_of(csv, o).find("log.csv: error: resampling at 1e-300 s gives 2e+297 samples of 3"), std::string::npos)
      << error_of(csv, o);
  o.resample_s = 0.002 / 2999;  // the most there may be
  EXPECT_EQ(make_experiment(parse_csv(csv, "log.csv"), o, 3).size(), 3000u);
}

TEST(IdentCsv, ATimeScaleThatIsNotPositiveIsRefused) {
  DataOptions o;
  o.channels["x"] = {"a.x", 1.0, 0.0};
  const std::string csv = "t,a.x\n0,0\n0.001,1\n0.002,2\n";
  o.time_scale = 0.0;  // every sample at t = 0: a sample period of 0
  EXPECT_EQ(error_of(csv, o), "log.csv: error: the time column's scale is 0: it must be a positive number of seconds per unit");
  o.time_scale = -1.0;
  EXPECT_EQ(error_of(csv, o), "log.csv: error: the time column's scale is -1: it must be a positive number of seconds per unit");
}

TEST(IdentFilters, SavitzkyGolayIsExactOnCubics) {
  std::vector<double> y(101);
  const double dt = 0.01;
  for (int i = 0; i < 101; ++i) {
    const double t = i * dt;
    y[i] = 2.0 - t + 3.0 * t * t - 0.5 * t * t * t;
  }
  const auto v = savgol(y, dt, 11, 1), a = savgol(y, dt, 11, 2);
  for (int i : {0, 3, 50, 97, 100}) {
    const double t = i * dt;
    EXPECT_NEAR(v[i], -1.0 + 6.0 * t - 1.5 * t * t, 1e-9) << i;
    EXPECT_NEAR(a[i], 6.0 - 3.0 * t, 1e-7) << i;
  }
}

TEST(IdentFilters, ZeroPhaseLowPassKeepsSlowSinesAndKillsFastOnes) {
  const double dt = 1e-3;
  std::vector<double> slow(4000), fast(4000);
  for (int i = 0; i < 4000; ++i) {
    slow[i] = std::sin(2 * M_PI * 1.0 * i * dt);
    fast[i] = std::sin(2 * M_PI * 200.0 * i * dt);
  }
  const auto s = lowpass_zero_phase(slow, dt, 20.0), f = lowpass_zero_phase(fast, dt, 20.0);
  // |H|² of the forward-backward 2nd-order Butterworth: 1/(1 + (f/fc)^4): 1 − 6e-6 at 1 Hz.
  for (int i = 500; i < 3500; i += 250) EXPECT_NEAR(s[i], slow[i], 1e-4) << i;  // no phase lag
  EXPECT_LT(rms(std::span(f).subspan(500, 3000)), 1e-3);
}

TEST(IdentStatistics, FitPercentAndWhiteness) {
  const std::vector<double> y{1, 2, 3, 4}, yh{1, 2, 3, 5};
  // ‖y − ŷ‖ = 1, ‖y − ȳ‖ = √5.
  EXPECT_NEAR(fit_percent(y, yh), 100.0 * (1.0 - 1.0 / std::sqrt(5.0)), 1e-12);
  std::vector<double> alt(1000);
  for (int i = 0; i < 1000; ++i) alt[i] = (i % 2) ? 1.0 : -1.0;
  const Whiteness w = residual_whiteness(alt, 10);
  EXPECT_NEAR(w.band, 2.576 / std::sqrt(1000.0), 1e-12);
  EXPECT_NEAR(w.acf[1], -0.999, 1e-9);
  EXPECT_EQ(w.outside, 10);
}
