// System (b): lightly damped second order ω_n²/(s² + 2ζω_n s + ω_n²), ζ = 0.05, ω_n = 2π·8 Hz,
// ZOH-sampled at 1 ms, compared with its exact sampled response (see test_first_order.cpp).
// The decay time 1/(ζω_n) = 0.4 s sets the settle periods and times.
#include <gtest/gtest.h>

#include "lti.hpp"
#include "runs.hpp"

namespace fr = pneuma::analysis;
using namespace freqresp_test;

namespace {

constexpr double t_s = 1e-3;
const double omega_n = 2.0 * std::numbers::pi * 8.0;
const StateSpace<2> sampled = zoh(second_order(0.05, omega_n), t_s);

std::vector<double> plant(const std::vector<double>& u) { return simulate(sampled, u); }
std::complex<double> exact(double f_hz) { return discrete_response(sampled, f_hz, t_s); }

}  // namespace

TEST(SecondOrder, Multisine) {
  fr::MultisineSpec s;
  s.f_min_hz = 0.5;
  s.f_max_hz = 100.0;
  s.lines = 120;
  s.period_samples = 8192;
  s.amplitude = 1.0;
  s.periods = 3;
  s.settle_periods = 1;  // 8.2 s, 20 decay times
  const fr::PeriodicEstimate e = run_multisine(plant, s, t_s);
  const Errors err = compare(e.response, exact, 0.99, "second order / multisine");
  EXPECT_GE(err.points, 80u);
  EXPECT_LT(err.gain_pct, 1.0);
  EXPECT_LT(err.phase_deg, 1.0);
  EXPECT_LT(err.gain_pct, 1e-4);
  EXPECT_LT(err.phase_deg, 1e-4);
  // The line nearest 8 Hz shows the resonance: gain ≈ 1/(2ζ) = 10 there, phase near −90°.
  std::size_t near = 0;
  for (std::size_t i = 0; i < e.response.size(); ++i) {
    if (std::abs(e.response.f_hz[i] - 8.0) < std::abs(e.response.f_hz[near] - 8.0)) near = i;
  }
  EXPECT_GT(e.response.gain(near), 5.0);
}

TEST(SecondOrder, LogChirpAsRepeatedBlocks) {
  const fr::LogChirpSpec s{.f_min_hz = 0.5, .f_max_hz = 100.0, .duration_s = 20.0, .amplitude = 1.0,
                           .rest_s = 4.0, .repeats = 3, .settle_blocks = 1};
  const fr::PeriodicEstimate e = run_chirp_blocks(plant, s, t_s);
  const Errors err = compare(e.response, exact, 0.99, "second order / log chirp, periodic blocks");
  EXPECT_GE(err.points, 2000u);
  EXPECT_LT(err.gain_pct, 1e-4);
  EXPECT_LT(err.phase_deg, 1e-4);
}

TEST(SecondOrder, LogChirpByWelch) {
  // Welch on a sweep through a lightly damped resonance is biased by the segment window (the
  // response rings 0.4 s across segment edges); a slow sweep and 4 s segments keep it under 1 %.
  const fr::LogChirpSpec s{.f_min_hz = 0.5, .f_max_hz = 100.0, .duration_s = 600.0, .amplitude = 1.0, .rest_s = 5.0};
  const fr::H1Estimate e = run_chirp_welch(plant, s, t_s, 4096);
  const fr::FrequencyResponse band = fr::restrict_band(e.response, 1.0, 95.0);
  const Errors err = compare(band, exact, 0.99, "second order / log chirp, Welch H1");
  EXPECT_GE(err.points, 300u);
  EXPECT_LT(err.gain_pct, 1.0);
  EXPECT_LT(err.phase_deg, 1.0);
}

TEST(SecondOrder, SteppedSine) {
  fr::SteppedSineSpec s;
  s.f_hz = log_frequencies(0.5, 100.0, 20);
  for (double f : {7.5, 7.9, 8.0, 8.1, 8.5}) s.f_hz.push_back(f);
  s.amplitude = 1.0;
  s.settle_s = 4.0;  // 10 decay times
  s.cycles = 20;
  const fr::SteppedEstimate e = run_stepped(plant, s, t_s);
  const Errors err = compare(e.response, exact, 0.99, "second order / stepped sine");
  EXPECT_EQ(err.points, 25u);
  EXPECT_LT(err.gain_pct, 1.0);
  EXPECT_LT(err.phase_deg, 1.0);
}
