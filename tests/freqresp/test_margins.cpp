// Margins, bandwidth and peak on analytic responses, where the answers are known in closed form,
// and the behaviour when a quantity does not exist in the band or points are unreliable.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "pneuma/analysis/freqresp/margins.hpp"
#include "pneuma/analysis/freqresp/phase.hpp"
#include "runs.hpp"

namespace fr = pneuma::analysis;
using freqresp_test::log_frequencies;
using std::numbers::pi;

namespace {

const std::complex<double> j(0.0, 1.0);

// K e^{−sτ}/s: |L| = K/ω, ∠L = −90° − ωτ.
fr::FrequencyResponse integrator_delay(double k, double tau_s, double f0, double f1, std::size_t n) {
  return fr::evaluate_on_grid(log_frequencies(f0, f1, n), [&](double f) {
    const double w = 2.0 * pi * f;
    return k * std::exp(-j * w * tau_s) / (j * w);
  });
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(Margins, IntegratorWithDelay) {
  const double k = 20.0;
  const double tau = 0.01;
  const fr::Margins m = fr::loop_margins(integrator_delay(k, tau, 0.1, 100.0, 300));
  ASSERT_TRUE(m.phase_margin) << m.phase_margin_note;
  EXPECT_NEAR(m.phase_margin->omega_rad_s, k, 1e-6 * k);  // log|L| is linear in log f: exact
  EXPECT_NEAR(m.phase_margin->phase_margin_deg, 90.0 - k * tau * 180.0 / pi, 0.01);
  // Phase crossovers at ωτ = π/2 + 2πk; of these only k = 0 lies in 0.1 … 100 Hz (ω ≤ 628 rad/s).
  ASSERT_TRUE(m.gain_margin) << m.gain_margin_note;
  const double w_pc = (pi / 2.0) / tau;
  EXPECT_NEAR(m.gain_margin->omega_rad_s, w_pc, 1e-3 * w_pc);
  EXPECT_NEAR(m.gain_margin->gain_margin_db, 20.0 * std::log10(w_pc / k), 0.01);
  EXPECT_EQ(m.gain_margin->phase_deg, -180.0);
}

TEST(Margins, EveryPhaseCrossoverIsListedAndTheSmallestMarginChosen) {
  const double k = 20.0;
  const double tau = 0.01;
  const fr::Margins m = fr::loop_margins(integrator_delay(k, tau, 0.1, 400.0, 3000));
  // ωτ = π/2 + 2πn for ω ≤ 2π·400: n = 0 … 3.
  ASSERT_EQ(m.phase_crossovers.size(), 4u);
  for (std::size_t n = 0; n < 4; ++n) {
    const double w = (pi / 2.0 + 2.0 * pi * double(n)) / tau;
    EXPECT_NEAR(m.phase_crossovers[n].omega_rad_s / w, 1.0, 1e-3);
    EXPECT_EQ(m.phase_crossovers[n].phase_deg, -180.0 - 360.0 * double(n));
  }
  EXPECT_NEAR(m.gain_margin->omega_rad_s, m.phase_crossovers[0].omega_rad_s, 1e-9);
}

TEST(Margins, UnstableLoopHasNegativeMargins) {
  // ω_c τ = 2 rad = 115° of delay: PM = 90° − 115° < 0, and the phase crossover lies below ω_c.
  const fr::Margins m = fr::loop_margins(integrator_delay(100.0, 0.02, 0.1, 100.0, 400));
  ASSERT_TRUE(m.phase_margin && m.gain_margin);
  EXPECT_NEAR(m.phase_margin->phase_margin_deg, 90.0 - 2.0 * 180.0 / pi, 0.05);
  EXPECT_LT(m.gain_margin->gain_margin_db, 0.0);
}

TEST(Margins, AbsentCrossoversAreSaidNotGuessed) {
  // 100/s over 1 … 10 Hz: |L| from 16 down to 1.6, phase −90° throughout.
  const fr::FrequencyResponse l =
      fr::evaluate_on_grid(log_frequencies(1.0, 10.0, 50), [](double f) { return 100.0 / (j * 2.0 * pi * f); });
  const fr::Margins m = fr::loop_margins(l);
  EXPECT_FALSE(m.phase_margin);
  EXPECT_FALSE(m.gain_margin);
  EXPECT_TRUE(contains(m.phase_margin_note, "no gain crossover")) << m.phase_margin_note;
  EXPECT_TRUE(contains(m.phase_margin_note, "above 1")) << m.phase_margin_note;
  EXPECT_TRUE(contains(m.phase_margin_note, "[1, 10] Hz")) << m.phase_margin_note;
  EXPECT_TRUE(contains(m.gain_margin_note, "no phase crossover")) << m.gain_margin_note;
  EXPECT_TRUE(m.gain_crossovers.empty());
}

TEST(Margins, UnreliablePointsAreIgnored) {
  fr::FrequencyResponse l = integrator_delay(20.0, 0.01, 0.1, 100.0, 300);
  l.coherence.assign(l.size(), 1.0);
  // Garbage at low coherence that would add crossovers and wrap the phase.
  for (std::size_t i = 10; i < l.size(); i += 37) {
    l.h[i] = std::polar(1e-3, 2.5);
    l.coherence[i] = 0.2;
  }
  const fr::Margins clean = fr::loop_margins(integrator_delay(20.0, 0.01, 0.1, 100.0, 300));
  const fr::Margins m = fr::loop_margins(l, {.coherence_min = 0.9});
  ASSERT_EQ(m.gain_crossovers.size(), 1u);
  EXPECT_NEAR(m.phase_margin->phase_margin_deg, clean.phase_margin->phase_margin_deg, 0.05);
  EXPECT_NEAR(m.gain_margin->gain_margin_db, clean.gain_margin->gain_margin_db, 0.05);
  EXPECT_GT(fr::loop_margins(l, {.coherence_min = 0.0}).gain_crossovers.size(), 1u);  // without the threshold
  const std::vector<double> phase = fr::unwrap_phase_deg(l, {0.9, 90.0});
  for (std::size_t i = 0; i < l.size(); ++i) {
    if (l.coherence[i] < 0.9) continue;
    EXPECT_NEAR(phase[i], -90.0 - 2.0 * pi * l.f_hz[i] * 0.01 * 180.0 / pi, 1e-6);
  }
}

TEST(Margins, TooFewReliablePointsThrow) {
  fr::FrequencyResponse l = integrator_delay(20.0, 0.01, 0.1, 100.0, 10);
  l.coherence.assign(l.size(), 0.5);
  EXPECT_THROW(fr::loop_margins(l), std::invalid_argument);
}

TEST(Bandwidth, FirstOrderLagIsItsCornerFrequency) {
  const double tau = 0.02;
  const fr::FrequencyResponse t =
      fr::evaluate_on_grid(log_frequencies(0.01, 100.0, 200), [&](double f) { return 1.0 / (tau * j * 2.0 * pi * f + 1.0); });
  const fr::Bandwidth bw = fr::bandwidth_3db(t);
  ASSERT_TRUE(bw.f_hz) << bw.note;
  EXPECT_NEAR(*bw.f_hz, 1.0 / (2.0 * pi * tau), 2e-3 / (2.0 * pi * tau));
  EXPECT_NEAR(*bw.omega_rad_s(), 1.0 / tau, 2e-3 / tau);
  const fr::ResonancePeak p = fr::resonance_peak(t);
  EXPECT_FALSE(p.f_hz);
  EXPECT_TRUE(contains(p.note, "lowest")) << p.note;
  const fr::Bandwidth none = fr::bandwidth_3db(fr::restrict_band(t, 0.01, 5.0));
  EXPECT_FALSE(none.f_hz);
  EXPECT_TRUE(contains(none.note, "no −3 dB point")) << none.note;
}

TEST(Bandwidth, SecondOrderPeakAndBandwidthMatchTheFormulas) {
  const double zeta = 0.05;
  const double wn = 2.0 * pi * 8.0;
  const fr::FrequencyResponse t = fr::evaluate_on_grid(log_frequencies(0.5, 100.0, 400), [&](double f) {
    const std::complex<double> s = j * 2.0 * pi * f;
    return wn * wn / (s * s + 2.0 * zeta * wn * s + wn * wn);
  });
  const fr::ResonancePeak p = fr::resonance_peak(t);
  ASSERT_TRUE(p.f_hz) << p.note;
  // M_r = 1/(2ζ√(1 − ζ²)) at ω_r = ω_n √(1 − 2ζ²).
  const double m_r = 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta));
  const double w_r = wn * std::sqrt(1.0 - 2.0 * zeta * zeta);
  EXPECT_NEAR(p.gain / m_r, 1.0, 0.01);
  EXPECT_NEAR(2.0 * pi * *p.f_hz / w_r, 1.0, 0.002);
  // ω_bw = ω_n (1 − 2ζ² + √(4ζ⁴ − 4ζ² + 2))^½.
  const double w_bw = wn * std::sqrt(1.0 - 2.0 * zeta * zeta + std::sqrt(4.0 * std::pow(zeta, 4) - 4.0 * zeta * zeta + 2.0));
  const fr::Bandwidth bw = fr::bandwidth_3db(t);
  ASSERT_TRUE(bw.f_hz);
  EXPECT_NEAR(*bw.omega_rad_s() / w_bw, 1.0, 0.002);
}
