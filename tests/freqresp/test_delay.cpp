// System (c): a pure delay of 7 samples, H(e^{jωT}) = e^{−j7ωT} exactly (no ZOH question). The
// phase runs to −1008° at 400 Hz, which also exercises the unwrapping.
#include <gtest/gtest.h>

#include "lti.hpp"
#include "pneuma/analysis/freqresp/phase.hpp"
#include "runs.hpp"

namespace fr = pneuma::analysis;
using namespace freqresp_test;

namespace {

constexpr double t_s = 1e-3;
constexpr std::size_t delay_samples = 7;

std::vector<double> plant(const std::vector<double>& u) { return delayed(u, delay_samples); }
std::complex<double> exact(double f_hz) { return std::polar(1.0, -2.0 * std::numbers::pi * f_hz * t_s * delay_samples); }

void expect_unwrapped_phase_is_linear(const fr::FrequencyResponse& r) {
  const std::vector<double> phase = fr::unwrap_phase_deg(r, {0.99, 90.0});
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.coherence_at(i) <= 0.99) continue;
    EXPECT_NEAR(phase[i], -360.0 * r.f_hz[i] * t_s * delay_samples, 1.0) << r.f_hz[i];
  }
}

}  // namespace

TEST(Delay, Multisine) {
  fr::MultisineSpec s;
  s.f_min_hz = 0.5;
  s.f_max_hz = 400.0;
  s.lines = 100;
  s.period_samples = 4096;
  s.periods = 2;
  s.settle_periods = 1;
  const fr::PeriodicEstimate e = run_multisine(plant, s, t_s);
  const Errors err = compare(e.response, exact, 0.99, "delay / multisine");
  EXPECT_GE(err.points, 80u);
  EXPECT_LT(err.gain_pct, 1e-6);
  EXPECT_LT(err.phase_deg, 1e-6);
  expect_unwrapped_phase_is_linear(e.response);
  EXPECT_LT(fr::unwrap_phase_deg(e.response).back(), -900.0);
}

TEST(Delay, LogChirpAsRepeatedBlocks) {
  const fr::LogChirpSpec s{.f_min_hz = 0.5, .f_max_hz = 400.0, .duration_s = 8.0, .amplitude = 1.0,
                           .rest_s = 0.1, .repeats = 2, .settle_blocks = 0};
  const fr::PeriodicEstimate e = run_chirp_blocks(plant, s, t_s);
  const Errors err = compare(e.response, exact, 0.99, "delay / log chirp, periodic blocks");
  EXPECT_GE(err.points, 3000u);
  EXPECT_LT(err.gain_pct, 1e-6);
  EXPECT_LT(err.phase_deg, 1e-6);
  expect_unwrapped_phase_is_linear(e.response);
}

TEST(Delay, LogChirpByWelch) {
  // The rest after the sweep puts its last frequencies inside whole segments (see README).
  const fr::LogChirpSpec s{.f_min_hz = 0.5, .f_max_hz = 400.0, .duration_s = 120.0, .amplitude = 1.0, .rest_s = 5.0};
  const fr::H1Estimate e = run_chirp_welch(plant, s, t_s, 4096);
  const fr::FrequencyResponse band = fr::restrict_band(e.response, 1.0, 390.0);
  const Errors err = compare(band, exact, 0.99, "delay / log chirp, Welch H1");
  EXPECT_GE(err.points, 1000u);
  EXPECT_LT(err.gain_pct, 1.0);
  EXPECT_LT(err.phase_deg, 1.0);
}

TEST(Delay, SteppedSine) {
  fr::SteppedSineSpec s;
  s.f_hz = log_frequencies(0.5, 400.0, 60);  // adjacent steps < 180° apart in phase
  s.settle_s = 0.01;
  s.cycles = 5;
  const fr::SteppedEstimate e = run_stepped(plant, s, t_s);
  const Errors err = compare(e.response, exact, 0.99, "delay / stepped sine");
  EXPECT_EQ(err.points, 60u);
  EXPECT_LT(err.gain_pct, 1e-6);
  EXPECT_LT(err.phase_deg, 1e-6);
  expect_unwrapped_phase_is_linear(e.response);
}
