// Measurement noise: the coherence falls where the signal-to-noise ratio does, the variance
// estimates match the actual scatter, and averaging more periods shrinks the error as 1/√P.
// With noise, coherence > 0.99 bounds the SNR of one period (one segment), not the error of the
// average; so these tests judge the error against the estimated standard deviation σ̂_H, and
// apply the 1 % / 1° criterion where 3σ̂_H is below it.
#include <gtest/gtest.h>

#include <random>

#include "lti.hpp"
#include "runs.hpp"

namespace fr = pneuma::analysis;
using namespace freqresp_test;

namespace {

constexpr double t_s = 1e-3;
const StateSpace<1> sampled = zoh(first_order_lag(0.020), t_s);
std::complex<double> exact(double f_hz) { return discrete_response(sampled, f_hz, t_s); }

std::vector<double> with_noise(std::vector<double> y, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  for (double& v : y) v += g(rng);
  return y;
}

fr::MultisineSpec noisy_spec(std::size_t periods) {
  fr::MultisineSpec s;
  s.f_min_hz = 0.5;
  s.f_max_hz = 200.0;
  s.lines = 60;
  s.period_samples = 4096;
  s.amplitude = 1.0;
  s.periods = periods;
  s.settle_periods = 1;
  return s;
}

struct NoiseStats {
  double rms_relative_error;
  double mean_normalised_error;  ///< mean over lines of |Ĥ − H|²/σ̂²_H, ≈ 1 when σ̂² is right
  std::size_t outside_4_sigma;
};

NoiseStats stats(const fr::FrequencyResponse& r) {
  NoiseStats s{0.0, 0.0, 0};
  for (std::size_t i = 0; i < r.size(); ++i) {
    const std::complex<double> h = exact(r.f_hz[i]);
    const double err2 = std::norm(r.h[i] - h);
    s.rms_relative_error += err2 / std::norm(h);
    s.mean_normalised_error += err2 / r.variance[i];
    if (err2 > 16.0 * r.variance[i]) ++s.outside_4_sigma;
  }
  s.rms_relative_error = std::sqrt(s.rms_relative_error / double(r.size()));
  s.mean_normalised_error /= double(r.size());
  return s;
}

}  // namespace

TEST(Noise, PeriodicCoherenceFollowsTheSignalToNoiseRatio) {
  const double sigma = 0.1;
  const std::size_t periods = 16;
  const fr::Multisine g(noisy_spec(periods), t_s);
  const std::vector<double> u = samples(g);
  const std::vector<double> y = with_noise(simulate(sampled, u), sigma, 1);
  const fr::PeriodicEstimate e = fr::periodic_response(u, y, g.layout(), t_s);
  // Per period and line: signal |Y|² = (N a |H| / 2)², noise E|N|² = N σ²; the coherence of the
  // periods is |Ȳ|²/mean|Y_p|² → (|Y|² + Nσ²/P)/(|Y|² + Nσ²).
  const double n = 4096.0;
  double sum_abs = 0.0;
  std::size_t low = 0;
  for (std::size_t i = 0; i < e.response.size(); ++i) {
    const double signal = std::norm(n * g.line_amplitude() / 2.0 * exact(e.response.f_hz[i]));
    const double noise = n * sigma * sigma;
    const double expected = (signal + noise / double(periods)) / (signal + noise);
    sum_abs += std::abs(e.response.coherence[i] - expected);
    if (e.response.coherence[i] < 0.9) ++low;
  }
  const double mean_abs = sum_abs / double(e.response.size());
  std::printf("[noise] periodic coherence vs (S + N/P)/(S + N): mean difference %.3f; %zu of %zu lines below 0.9\n",
              mean_abs, low, e.response.size());
  EXPECT_LT(mean_abs, 0.05);
  EXPECT_GT(low, 5u);                          // the high-frequency lines, where |H| is small
  EXPECT_GT(e.response.coherence.front(), 0.99);
}

TEST(Noise, PeriodicVarianceMatchesTheScatterAndAveragingShrinksIt) {
  const double sigma = 0.02;
  NoiseStats by_periods[2];
  const std::size_t periods[2] = {4, 64};
  for (int k = 0; k < 2; ++k) {
    const fr::Multisine g(noisy_spec(periods[k]), t_s);
    const std::vector<double> u = samples(g);
    const std::vector<double> y = with_noise(simulate(sampled, u), sigma, 2);
    const fr::PeriodicEstimate e = fr::periodic_response(u, y, g.layout(), t_s);
    by_periods[k] = stats(e.response);
    std::printf("[noise] P = %2zu: rms relative error %.4f, mean |error|²/σ̂² %.2f, %zu lines outside 4σ̂\n", periods[k],
                by_periods[k].rms_relative_error, by_periods[k].mean_normalised_error, by_periods[k].outside_4_sigma);
    // Sample variances from few periods scatter (χ² with 2(P−1) degrees of freedom), hence the wide band at P = 4.
    EXPECT_GT(by_periods[k].mean_normalised_error, periods[k] == 4 ? 0.4 : 0.7);
    EXPECT_LT(by_periods[k].mean_normalised_error, periods[k] == 4 ? 3.0 : 1.4);
    EXPECT_LE(by_periods[k].outside_4_sigma, periods[k] == 4 ? 3u : 0u);

    // The 1 % / 1° criterion where the estimate's own 3σ̂ is inside it.
    std::size_t checked = 0;
    for (std::size_t i = 0; i < e.response.size(); ++i) {
      const std::complex<double> h = exact(e.response.f_hz[i]);
      if (3.0 * std::sqrt(e.response.variance[i]) > 0.01 * std::abs(h)) continue;
      EXPECT_NEAR(std::abs(e.response.h[i]) / std::abs(h), 1.0, 0.01) << e.response.f_hz[i];
      EXPECT_NEAR(std::arg(e.response.h[i] / h) * 180.0 / std::numbers::pi, 0.0, 1.0) << e.response.f_hz[i];
      ++checked;
    }
    if (periods[k] == 64) {
      EXPECT_GT(checked, 10u);
    }
  }
  // 16 times the periods: 4 times smaller error.
  const double ratio = by_periods[0].rms_relative_error / by_periods[1].rms_relative_error;
  std::printf("[noise] error ratio P = 4 : P = 64 is %.2f (1/sqrt(P) predicts 4)\n", ratio);
  EXPECT_GT(ratio, 2.8);
  EXPECT_LT(ratio, 5.5);
}

TEST(Noise, WelchCoherenceMatchesTheory) {
  // White input through the lag plus white output noise: γ² = |H|²σ_u²/(|H|²σ_u² + σ_n²).
  const double sigma_u = 1.0;
  const double sigma_n = 0.3;
  const std::vector<double> u = with_noise(std::vector<double>(1 << 19, 0.0), sigma_u, 3);
  const std::vector<double> y_clean = simulate(sampled, u);
  const std::vector<double> y = with_noise(y_clean, sigma_n, 4);
  // Segments ≫ τ: the segment-edge (leakage) bias of H1 is of order τ/segment (2 % at 1024).
  const fr::H1Estimate e = fr::h1_welch(u, y, t_s, 4096, 0.5, fr::Window::hann);
  const fr::H1Estimate clean = fr::h1_welch(u, y_clean, t_s, 4096, 0.5, fr::Window::hann);
  double sum_abs = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < e.response.size(); ++i) {
    const double h2 = std::norm(exact(e.response.f_hz[i]));
    const double expected = h2 * sigma_u * sigma_u / (h2 * sigma_u * sigma_u + sigma_n * sigma_n);
    sum_abs += std::abs(e.response.coherence[i] - expected);
    ++n;
  }
  std::printf("[noise] Welch coherence, %zu segments: mean |γ̂² − γ²| = %.4f\n", e.segments, sum_abs / double(n));
  EXPECT_LT(sum_abs / double(n), 0.03);
  // Output noise does not bias H1: against the noise-free estimate from the same input (which
  // carries the same leakage bias), the mean relative change over the bins where each bin's own
  // scatter is small (γ² > 0.5: below 7 %) is near zero.
  std::complex<double> bias = 0.0;
  double bias_variance = 0.0;
  std::size_t used = 0;
  for (std::size_t i = 0; i < e.response.size(); ++i) {
    if (e.response.coherence[i] <= 0.5) continue;
    bias += e.response.h[i] / clean.response.h[i] - 1.0;
    bias_variance += e.response.variance[i] / std::norm(clean.response.h[i]);
    ++used;
  }
  ASSERT_GT(used, 100u);
  const double mean_change = std::abs(bias / double(used));
  const double predicted_sd = std::sqrt(bias_variance) / double(used);
  std::printf("[noise] Welch H1: mean relative change by the noise over %zu bins with coherence > 0.5: %.4f "
              "(scatter alone predicts %.4f)\n", used, mean_change, predicted_sd);
  // Within 3 standard deviations of zero; neighbouring Hann bins are correlated, hence not 2.
  EXPECT_LT(mean_change, 3.0 * predicted_sd);
  EXPECT_LT(mean_change, 0.02);
  const NoiseStats s = stats(e.response);
  std::printf("[noise] Welch: mean |error|²/σ̂² %.2f\n", s.mean_normalised_error);
  EXPECT_GT(s.mean_normalised_error, 0.5);
  EXPECT_LT(s.mean_normalised_error, 2.0);
}

TEST(Noise, SteppedSineCoherenceAndVariance) {
  fr::SteppedSineSpec spec;
  spec.f_hz = log_frequencies(0.5, 200.0, 25);
  spec.amplitude = 0.5;
  spec.settle_s = 0.2;
  spec.cycles = 40;
  const fr::SteppedSine g(spec, t_s);
  const std::vector<double> u = samples(g);
  const double sigma = 0.02;
  const std::vector<double> y = with_noise(simulate(sampled, u), sigma, 5);
  const fr::SteppedEstimate e = fr::stepped_sine_response(g, u, y);
  double worst = 0.0;
  for (std::size_t i = 0; i < e.response.size(); ++i) {
    const double signal = 0.5 * std::norm(spec.amplitude * exact(e.response.f_hz[i]));
    worst = std::max(worst, std::abs(e.response.coherence[i] - signal / (signal + sigma * sigma)));
  }
  const NoiseStats s = stats(e.response);
  std::printf("[noise] stepped sine: coherence vs SNR/(1 + SNR) worst difference %.3f, mean |error|²/σ̂² %.2f\n", worst,
              s.mean_normalised_error);
  EXPECT_LT(worst, 0.08);  // the window's noise variance itself scatters by √(2/M)
  EXPECT_GT(s.mean_normalised_error, 0.4);
  EXPECT_LT(s.mean_normalised_error, 2.0);
  EXPECT_EQ(s.outside_4_sigma, 0u);
}
