// Nonlinear plants measured at two amplitudes: the measured gain is the describing function
// (the best linear approximation) and moves with amplitude, in the direction the nonlinearity
// predicts. Plants are static nonlinearities before the ZOH-sampled lag 1/(τs + 1), τ = 20 ms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lti.hpp"
#include "runs.hpp"

namespace fr = pneuma::analysis;
using namespace freqresp_test;

namespace {

constexpr double t_s = 1e-3;
const StateSpace<1> lag = zoh(first_order_lag(0.020), t_s);
std::complex<double> linear(double f_hz) { return discrete_response(lag, f_hz, t_s); }

// Describing function of a unit saturation for a sine of amplitude A ≥ 1:
// N(A) = (2/π)(asin(1/A) + (1/A)√(1 − 1/A²)) (Gelb & Vander Velde 1968).
double saturation_df(double a) {
  const double r = 1.0 / a;
  return 2.0 / std::numbers::pi * (std::asin(r) + r * std::sqrt(1.0 - r * r));
}

}  // namespace

TEST(Nonlinear, SaturationLowersTheGainAtLargeAmplitude) {
  const auto plant = [](const std::vector<double>& u) {
    std::vector<double> x(u.size());
    std::transform(u.begin(), u.end(), x.begin(), [](double v) { return std::clamp(v, -1.0, 1.0); });
    return simulate(lag, x);
  };
  fr::SteppedSineSpec s;
  s.f_hz = {1.0, 5.0, 20.0};
  s.settle_s = 0.2;
  s.cycles = 10;
  s.amplitude = 0.5;
  const fr::SteppedEstimate small = run_stepped(plant, s, t_s);
  s.amplitude = 3.0;
  const fr::SteppedEstimate large = run_stepped(plant, s, t_s);
  for (std::size_t i = 0; i < 3; ++i) {
    const double f = small.response.f_hz[i];
    const double g_small = small.response.gain(i) / std::abs(linear(f));
    const double g_large = large.response.gain(i) / std::abs(linear(f));
    const double dphase = std::arg(large.response.h[i] / small.response.h[i]) * 180.0 / std::numbers::pi;
    std::printf("[nonlinear] saturation ±1 at %5.2f Hz: gain/linear %.4f at amplitude 0.5, %.4f at amplitude 3 "
                "(describing function %.4f), phase change %.3f°, coherence %.3f\n",
                f, g_small, g_large, saturation_df(3.0), dphase, large.response.coherence[i]);
    EXPECT_NEAR(g_small, 1.0, 1e-4);  // below the limit the plant is linear (up to the e^{−10} settle transient)
    EXPECT_LT(g_large, g_small);
    EXPECT_NEAR(g_large, saturation_df(3.0), 0.005);
    EXPECT_NEAR(dphase, 0.0, 0.2);  // an odd memoryless nonlinearity has a real describing function
    EXPECT_LT(large.response.coherence[i], 0.999);  // harmonics: part of y is not at f
  }
}

TEST(Nonlinear, HardeningCubicRaisesTheGainAtLargeAmplitude) {
  // x + c x³ driven by a random-phase multisine of RMS σ: averaged over the (equal-amplitude)
  // lines, the measured gain is ⟨x, x + c x³⟩/⟨x, x⟩ = 1 + c E[x⁴]/σ² for the realisation played,
  // near Bussgang's 1 + 3cσ² for a Gaussian input (a multisine's kurtosis scatters around 3).
  const double c = 0.5;
  const auto plant = [c](const std::vector<double>& u) {
    std::vector<double> x(u.size());
    std::transform(u.begin(), u.end(), x.begin(), [c](double v) { return v + c * v * v * v; });
    return simulate(lag, x);
  };
  fr::MultisineSpec s;
  s.f_min_hz = 0.5;
  s.f_max_hz = 50.0;
  s.lines = 200;
  s.period_samples = 4096;
  s.periods = 4;
  s.settle_periods = 1;
  s.phases = fr::MultisinePhases::random;
  s.amplitude_measure = fr::AmplitudeMeasure::rms;
  double mean_gain[2] = {0.0, 0.0};
  const double rms[2] = {0.05, 0.5};
  for (int k = 0; k < 2; ++k) {
    s.amplitude = rms[k];
    const fr::Multisine g(s, t_s);
    const fr::PeriodicEstimate e = run_multisine(plant, s, t_s);
    for (std::size_t i = 0; i < e.response.size(); ++i) mean_gain[k] += std::real(e.response.h[i] / linear(e.response.f_hz[i]));
    mean_gain[k] /= double(e.response.size());
    double m2 = 0.0;
    double m4 = 0.0;
    for (std::int64_t n = 0; n < 4096; ++n) {
      m2 += std::pow(g.value(n), 2) / 4096.0;
      m4 += std::pow(g.value(n), 4) / 4096.0;
    }
    const double predicted = 1.0 + c * m4 / m2;
    std::printf("[nonlinear] cubic x + %.1f x³, multisine RMS %.2f: mean gain/linear %.4f (1 + c E[x⁴]/σ² = %.4f, "
                "Bussgang 1 + 3cσ² = %.4f)\n", c, rms[k], mean_gain[k], predicted, 1.0 + 3.0 * c * rms[k] * rms[k]);
    EXPECT_NEAR(mean_gain[k], predicted, 1e-3);
    EXPECT_NEAR(mean_gain[k], 1.0 + 3.0 * c * rms[k] * rms[k], 0.1 * (3.0 * c * rms[k] * rms[k]));
  }
  EXPECT_GT(mean_gain[1], mean_gain[0]);
}
