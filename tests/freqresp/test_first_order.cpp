// System (a): first-order lag 1/(τs + 1), τ = 20 ms, ZOH-sampled at T = 1 ms. Every estimate
// is compared with the exact sampled response H_d(e^{jωT}) = C (e^{jωT} I − A_d)^{-1} B_d of the
// ZOH equivalent, which is what the simulation realises; the continuous H(jω) differs from it by
// about the ZOH's half-sample delay (ωT/2: 1.8° at 10 Hz), too much for the 1° criterion.
#include <gtest/gtest.h>

#include "lti.hpp"
#include "runs.hpp"

namespace fr = pneuma::analysis;
using namespace freqresp_test;

namespace {

constexpr double t_s = 1e-3;
const StateSpace<1> continuous = first_order_lag(0.020);
const StateSpace<1> sampled = zoh(continuous, t_s);

std::vector<double> plant(const std::vector<double>& u) { return simulate(sampled, u); }
std::complex<double> exact(double f_hz) { return discrete_response(sampled, f_hz, t_s); }

}  // namespace

TEST(FirstOrderLag, Multisine) {
  fr::MultisineSpec s;
  s.f_min_hz = 0.5;
  s.f_max_hz = 200.0;
  s.lines = 60;
  s.period_samples = 4096;
  s.amplitude = 1.0;
  s.periods = 4;
  s.settle_periods = 1;
  const fr::PeriodicEstimate e = run_multisine(plant, s, t_s);
  const Errors err = compare(e.response, exact, 0.99, "lag / multisine");
  EXPECT_GE(err.points, 40u);
  EXPECT_LT(err.gain_pct, 1.0);
  EXPECT_LT(err.phase_deg, 1.0);
  // Noise-free and periodic, the estimate is exact to rounding.
  EXPECT_LT(err.gain_pct, 1e-6);
  EXPECT_LT(err.phase_deg, 1e-6);
}

TEST(FirstOrderLag, LogChirpAsRepeatedBlocks) {
  const fr::LogChirpSpec s{.f_min_hz = 0.5, .f_max_hz = 200.0, .duration_s = 8.0, .amplitude = 1.0,
                           .rest_s = 0.5, .repeats = 3, .settle_blocks = 1};
  const fr::PeriodicEstimate e = run_chirp_blocks(plant, s, t_s);
  const Errors err = compare(e.response, exact, 0.99, "lag / log chirp, periodic blocks");
  EXPECT_GE(err.points, 1000u);
  EXPECT_LT(err.gain_pct, 1e-6);
  EXPECT_LT(err.phase_deg, 1e-6);
}

TEST(FirstOrderLag, LogChirpByWelch) {
  const fr::LogChirpSpec s{.f_min_hz = 0.5, .f_max_hz = 200.0, .duration_s = 120.0, .amplitude = 1.0, .rest_s = 5.0};
  const fr::H1Estimate e = run_chirp_welch(plant, s, t_s, 4096);
  const fr::FrequencyResponse band = fr::restrict_band(e.response, 1.0, 190.0);
  const Errors err = compare(band, exact, 0.99, "lag / log chirp, Welch H1");
  EXPECT_GE(err.points, 500u);
  EXPECT_LT(err.gain_pct, 1.0);
  EXPECT_LT(err.phase_deg, 1.0);
}

TEST(FirstOrderLag, SteppedSine) {
  fr::SteppedSineSpec s;
  s.f_hz = log_frequencies(0.5, 200.0, 15);
  s.amplitude = 1.0;
  s.settle_s = 0.2;
  s.cycles = 10;
  const fr::SteppedEstimate e = run_stepped(plant, s, t_s);
  const Errors err = compare(e.response, exact, 0.99, "lag / stepped sine");
  EXPECT_EQ(err.points, 15u);
  EXPECT_LT(err.gain_pct, 1.0);
  EXPECT_LT(err.phase_deg, 1.0);
  EXPECT_LT(err.gain_pct, 1e-3);  // the transient after 10 τ is e^{−10} of the step's start
}

TEST(FirstOrderLag, ContinuousModelDiffersByTheHoldsHalfSample) {
  fr::MultisineSpec s;
  s.f_min_hz = 0.5;
  s.f_max_hz = 200.0;
  s.lines = 60;
  s.period_samples = 4096;
  s.periods = 2;
  const fr::PeriodicEstimate e = run_multisine(plant, s, t_s);
  for (std::size_t i = 0; i < e.response.size(); ++i) {
    const double f = e.response.f_hz[i];
    const double against_continuous = std::arg(e.response.h[i] / continuous_response(continuous, f)) * 180.0 / std::numbers::pi;
    // The ZOH equivalent lags the continuous lag by ≈ ωT/2 (exactly so as ωT → 0).
    const double half_sample = -180.0 * f * t_s;
    EXPECT_NEAR(against_continuous, half_sample, 0.02 * std::abs(half_sample) + 1e-6) << f;
  }
  EXPECT_GT(180.0 * 50.0 * t_s, 1.0);  // above ~5.6 Hz, comparing with H(jω) would break the 1° criterion
}
