// pneuma freqresp's measurement on graphs whose responses have closed forms (the blocks'
// exact discrete models, tick T = 1 ms): a first-order lag, a pure delay, a loop of two lags
// and a gain (lightly damped closed loop) broken at its summing point, and a saturation at
// two amplitudes. Gain within 1 % and phase within 1° wherever the coherence is above 0.99.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <ranges>

#include "graph_fixture.hpp"
#include "pneuma/analysis/freqresp/phase.hpp"
#include "pneuma/analysis/freqresp_graph.hpp"
#include "pneuma/base/json.hpp"

using namespace pneuma::analysis;
using cd = std::complex<double>;

namespace {

constexpr double kT = 1e-3, kPi = 3.14159265358979323846;

std::string graph_file(const std::string& name, const std::string& blocks) {
  const auto path = pneuma::testing::scratch_dir("freqresp_graph") / (name + ".yaml");
  std::ofstream(path) << "tick: 1ms\nduration: 1s\nblocks:\n" << blocks;
  return path.string();
}

cd z_of(double f_hz) { return std::polar(1.0, 2 * kPi * f_hz * kT); }

// basic.lowpass: y(k+1) = a y(k) + (1 − a) u(k), a = exp(−T/τ): (1 − a)/(z − a)
cd lag(double f_hz, double tau) {
  const double a = std::exp(-kT / tau);
  return (1 - a) / (z_of(f_hz) - a);
}

double phase_deg(cd h) { return std::arg(h) * 180 / kPi; }

double wrap_deg(double d) { return std::remainder(d, 360.0); }

/// Every point with coherence > 0.99 agrees with `model` to 1 % in gain and 1° in phase;
/// returns how many were compared.
template <class Model>
int expect_matches(const FrequencyResponse& r, Model model, const std::string& what) {
  int compared = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.coherence[i] <= 0.99) continue;
    const cd want = model(r.f_hz[i]);
    EXPECT_NEAR(std::abs(r.h[i]) / std::abs(want), 1.0, 0.01) << what << " gain at " << r.f_hz[i] << " Hz";
    EXPECT_NEAR(wrap_deg(phase_deg(r.h[i]) - phase_deg(want)), 0.0, 1.0) << what << " phase at " << r.f_hz[i] << " Hz";
    ++compared;
  }
  return compared;
}

const FreqRespCurve& curve(const FreqRespResult& r, const std::string& name) {
  for (const auto& c : r.curves)
    if (c.name == name) return c;
  throw std::runtime_error("no curve " + name);
}

FreqRespOptions options(const std::string& graph, const std::string& inject, std::vector<std::string> measure) {
  FreqRespOptions o;
  o.graph = graph;
  o.inject = inject;
  o.measure = std::move(measure);
  o.amplitude = 0.5;
  o.f_min_hz = 0.5;
  o.f_max_hz = 200;
  o.lines = 25;
  o.periods = 4;
  o.start_s = 0.5;
  return o;
}

}  // namespace

TEST(FreqRespGraph, FirstOrderLagMatchesItsExactDiscreteModel) {
  const auto g = graph_file("lag", "  lag: {type: basic.lowpass, params: {tau: 20ms}, inputs: {u: 0.2}}\n");
  for (const char* excitation : {"multisine", "stepped_sine"}) {
    auto o = options(g, "lag.u", {"lag.y"});
    o.excitation = excitation;
    const auto r = measure_freqresp(o);
    EXPECT_FALSE(r.margins) << "the lag's input reads a constant: no loop is broken";
    const auto& c = curve(r, "lag.y/d");
    EXPECT_GE(expect_matches(c.response, [](double f) { return lag(f, 0.02); }, excitation), 20) << excitation;
    // the -3 dB point of the exact model, 1/(2π τ) ≈ 7.96 Hz less the hold's effect
    ASSERT_TRUE(c.bandwidth && c.bandwidth->f_hz) << excitation;
    EXPECT_NEAR(*c.bandwidth->f_hz, 1 / (2 * kPi * 0.02), 0.02 * 7.96) << excitation;
  }
}

TEST(FreqRespGraph, PureDelayHasUnitGainAndPhaseMinusOmegaTimesTheDelay) {
  std::string chain = "  src: {type: basic.constant, params: {value: [0]}}\n";
  std::string prev = "src.y";
  for (int i = 0; i < 5; ++i) {
    chain += "  z" + std::to_string(i) + ": {type: basic.delay, inputs: {u: " + prev + "}}\n";
    prev = "z" + std::to_string(i) + ".y";
  }
  const auto r = measure_freqresp(options(graph_file("delay", chain), "z0.u", {"z4.y"}));
  const auto& c = curve(r, "z4.y/d");
  EXPECT_GE(expect_matches(c.response, [](double f) { return std::polar(1.0, -2 * kPi * f * 5 * kT); }, "5 ms delay"), 20);
  // unwrapped, the phase falls past −180° (360° · 200 Hz · 5 ms = 360°) without a jump
  const auto ph = unwrap_phase_deg(c.response, {.coherence_min = 0.99});
  EXPECT_NEAR(ph.back(), -360 * c.response.f_hz.back() * 5 * kT, 1.0);
}

TEST(FreqRespGraph, ALoopBrokenAtItsSummingPointGivesTheClosedFormLoopGainAndMargins) {
  // L = K (1 − a)²/(z − a)², K = 50, τ = 50 ms: a lightly damped closed loop (ζ ≈ 0.14)
  const auto g = graph_file("loop", "  lp1: {type: basic.lowpass, params: {tau: 50ms}, inputs: {u: fb.y}}\n"
                                     "  lp2: {type: basic.lowpass, params: {tau: 50ms}, inputs: {u: lp1.y}}\n"
                                     "  fb: {type: basic.gain, params: {k: -50}, inputs: {u: lp2.y}}\n");
  auto o = options(g, "lp1.u", {"lp2.y"});
  o.amplitude = 0.2;
  const auto r = measure_freqresp(o);
  auto L = [](double f) { return 50.0 * lag(f, 0.05) * lag(f, 0.05); };
  EXPECT_GE(expect_matches(curve(r, "L").response, L, "L"), 20);
  EXPECT_GE(expect_matches(curve(r, "T").response, [&](double f) { return L(f) / (1.0 + L(f)); }, "T"), 20);
  EXPECT_GE(expect_matches(curve(r, "S").response, [&](double f) { return 1.0 / (1.0 + L(f)); }, "S"), 20);
  // the closed form's crossover and phase margin, found on a fine grid
  double f_c = 0;
  for (double f = 0.5; f < 200; f *= 1.0001)
    if (std::abs(L(f)) >= 1 && std::abs(L(f * 1.0001)) < 1) f_c = f;
  ASSERT_TRUE(r.margins && r.margins->phase_margin) << (r.margins ? r.margins->phase_margin_note : "no margins");
  EXPECT_NEAR(r.margins->phase_margin->f_hz / f_c, 1.0, 0.01);
  EXPECT_NEAR(r.margins->phase_margin->phase_margin_deg, 180 + phase_deg(L(f_c)), 1.0);
  // T's resonance (ζ ≈ 0.14): more than 6 dB over its low-frequency gain, found within a
  // step of the lines' grid (25 lines over 0.5-200 Hz, 28 % apart) of the closed form's peak
  double f_pk = 0, g_pk = 0;
  for (double f = 0.5; f < 200; f *= 1.0001)
    if (std::abs(L(f) / (1.0 + L(f))) > g_pk) g_pk = std::abs(L(f) / (1.0 + L(f))), f_pk = f;
  const auto& T = curve(r, "T");
  ASSERT_TRUE(T.peak && T.peak->f_hz);
  EXPECT_GT(T.peak->relative_db, 6.0);
  EXPECT_NEAR(std::log(*T.peak->f_hz / f_pk), 0.0, std::log(200 / 0.5) / 24);
}

TEST(FreqRespGraph, ASaturationsGainDependsOnTheAmplitudeItIsMeasuredAt) {
  const auto g = graph_file("sat", "  src: {type: basic.constant, params: {value: [0]}}\n"
                                    "  sat: {type: basic.saturation, params: {lower: -1, upper: 1}, inputs: {u: src.y}}\n");
  auto o = options(g, "sat.u", {"sat.y"});
  o.amplitude = 0.9;  // inside the limits: linear, unit gain
  const auto small = measure_freqresp(o);
  for (double gain : curve(small, "sat.y/d").response.h | std::views::transform([](cd h) { return std::abs(h); }))
    EXPECT_NEAR(gain, 1.0, 1e-9);
  o.amplitude = 3.0;  // clipped: the fundamental of each line is smaller
  const auto large = measure_freqresp(o);
  const auto& h = curve(large, "sat.y/d").response.h;
  double mean = 0;
  for (cd x : h) mean += std::abs(x) / static_cast<double>(h.size());
  EXPECT_LT(mean, 0.8);
  EXPECT_GT(mean, 0.1);
}

TEST(FreqRespGraph, BadOptionsAreLocatedErrors) {
  const auto g = graph_file("bad", "  src: {type: basic.constant, params: {value: [0]}}\n"
                                    "  lag: {type: basic.lowpass, params: {tau: 20ms}, inputs: {u: src.y}}\n");
  auto o = options(g, "lag.u", {"lag.y"});
  o.f_max_hz = 600;
  try {
    measure_freqresp(o);
    FAIL() << "a band past Nyquist";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Nyquist = 500 Hz"), std::string::npos) << e.what();
  }
  o = options(g, "lag.v", {"lag.y"});
  try {
    measure_freqresp(o);
    FAIL() << "an input that is not there";
  } catch (const pneuma::GraphError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml:5:3: error: --inject 'lag.v': block 'lag' has no input 'v'"), std::string::npos) << m;
  }
  o = options(g, "nope.u", {"lag.y"});
  EXPECT_THROW(measure_freqresp(o), pneuma::GraphError);
  o = options(g, "lag.u", {"lag.nothing"});
  try {
    measure_freqresp(o);
    FAIL() << "an unknown signal";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("lag.nothing"), std::string::npos) << e.what();
  }
}

TEST(FreqRespCli, WritesTheBodeTableTheSummaryAndSaysTheMargins) {
  using pneuma::testing::pneuma_cmd;
  const auto g = graph_file("cli", "  lp1: {type: basic.lowpass, params: {tau: 50ms}, inputs: {u: fb.y}}\n"
                                    "  lp2: {type: basic.lowpass, params: {tau: 50ms}, inputs: {u: lp1.y}}\n"
                                    "  fb: {type: basic.gain, params: {k: -50}, inputs: {u: lp2.y}}\n");
  const auto out = pneuma::testing::scratch_dir("freqresp_cli");
  const auto r = pneuma_cmd("freqresp " + g + " --inject lp1.u --measure lp2.y --amplitude 0.2 --band 0.5Hz:200Hz --lines 25"
                            " --periods 4 --start 0.5s --no-figure --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("lp1.u (fb.y + d), multisine of peak 0.2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("loop gain L: crossover "), std::string::npos) << r.out;
  const std::string csv = pneuma::testing::file_text((out / "freqresp.csv").string());
  EXPECT_EQ(csv.rfind("f_hz,omega_rad_s,L_gain,L_gain_db,L_phase_deg,L_coherence,S_gain", 0), 0u) << csv.substr(0, 200);
  EXPECT_NE(csv.find("lp2.y/d_phase_deg"), std::string::npos);
  const auto j = nlohmann::json::parse(pneuma::testing::file_text((out / "freqresp.json").string()));
  EXPECT_EQ(j["injected"], "lp1.u (fb.y + d)");
  // what the measurement (checked against the closed form above) gives, written as it is
  auto o = options(g, "lp1.u", {"lp2.y"});
  o.amplitude = 0.2;
  const auto m = measure_freqresp(o);
  ASSERT_TRUE(m.margins && m.margins->phase_margin);
  EXPECT_DOUBLE_EQ(j["loop_gain"]["phase_margin_deg"].get<double>(), m.margins->phase_margin->phase_margin_deg);
  EXPECT_DOUBLE_EQ(j["loop_gain"]["crossover_hz"].get<double>(), m.margins->phase_margin->f_hz);
  EXPECT_EQ(j["responses"].size(), 4u);
}

TEST(FreqRespCli, UsageAndGraphErrorsHaveTheirExitCodes) {
  using pneuma::testing::pneuma_cmd;
  const auto g = graph_file("cli_bad", "  lag: {type: basic.lowpass, params: {tau: 20ms}, inputs: {u: 0}}\n");
  const auto out = pneuma::testing::scratch_dir("freqresp_cli_bad").string();
  auto r = pneuma_cmd("freqresp " + g + " --inject lag.u --amplitude 1 --out " + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("missing --band"), std::string::npos) << r.out;
  r = pneuma_cmd("freqresp " + g + " --inject lag.u --amplitude 1 --band 1Hz:2kHz --out " + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("Nyquist = 500 Hz"), std::string::npos) << r.out;
  r = pneuma_cmd("freqresp " + g + " --inject lag.x --amplitude 1 --band 1Hz:20Hz --out " + out);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("cli_bad.yaml:4:3: error: --inject 'lag.x'"), std::string::npos) << r.out;
  r = pneuma_cmd("freqresp " + g + " --inject lag.u --amplitude 1 --band 1Hz:20Hz --out " + g);
  EXPECT_EQ(r.code, 1) << r.out;
}
