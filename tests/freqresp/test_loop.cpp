// System (d): a sampled force loop, measured in closed loop by injection at the plant input.
//   plant   P(z) = T z^{−d}/(z − 1)  (ZOH of an integrator 1/s, then a d-sample transport delay)
//   control u_c = K (r − (y + n)),  n = sensor noise (the noise "elsewhere")
//   summing point at the plant input: v = e + d_inj with e = u_c
// so going round the loop from v back to e gives e = −L v with L(z) = K T z^{−d}/(z − 1).
// With e^{jωT} − 1 = 2j sin(ωT/2) e^{jωT/2}:
//   |L| = K T / (2 sin(ωT/2)),  ∠L = −90° − ωT (d + ½),
// hence the closed forms
//   ω_c  = (2/T) asin(K T / 2),            PM = 90° − ω_c T (d + ½) · 180°/π,
//   ω_pc = π / ((2d + 1) T),               GM = 2 sin(ω_pc T/2) / (K T).
#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "lti.hpp"
#include "pneuma/analysis/freqresp/margins.hpp"
#include "runs.hpp"

namespace fr = pneuma::analysis;
using namespace freqresp_test;
using std::numbers::pi;

namespace {

constexpr double t_s = 1e-3;
constexpr double k_gain = 40.0;  // 1/s
constexpr int d_samples = 20;
constexpr double sensor_noise = 0.0005;  // force units; the loop's d has peak 1

const double omega_c = 2.0 / t_s * std::asin(k_gain * t_s / 2.0);
const double pm_deg = 90.0 - omega_c * t_s * (d_samples + 0.5) * 180.0 / pi;
const double omega_pc = pi / ((2.0 * d_samples + 1.0) * t_s);
const double gm_db = 20.0 * std::log10(2.0 * std::sin(omega_pc * t_s / 2.0) / (k_gain * t_s));

std::complex<double> exact_loop(double f_hz) {
  const std::complex<double> z = std::polar(1.0, 2.0 * pi * f_hz * t_s);
  return k_gain * t_s * std::pow(z, -d_samples) / (z - 1.0);
}
std::complex<double> exact_closed_loop(double f_hz) { return exact_loop(f_hz) / (1.0 + exact_loop(f_hz)); }

struct LoopLog {
  std::vector<double> d, e, v;  // injection, signal into the sum, signal out of it
  std::vector<double> force;    // measured force y + n
};

LoopLog run_loop(std::span<const double> d_inj, std::span<const double> r, double noise_sigma, std::uint64_t seed) {
  LoopLog log;
  const std::size_t n = d_inj.size();
  log.d.assign(d_inj.begin(), d_inj.end());
  log.e.resize(n);
  log.v.resize(n);
  log.force.resize(n);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_sigma);
  std::deque<double> pipe(d_samples, 0.0);
  double x = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    log.force[i] = x + noise(rng);
    log.e[i] = k_gain * ((r.empty() ? 0.0 : r[i]) - log.force[i]);
    log.v[i] = log.e[i] + d_inj[i];
    pipe.push_back(log.v[i]);
    x += t_s * pipe.front();
    pipe.pop_front();
  }
  return log;
}

fr::MultisineSpec injection_spec(std::size_t periods = 16) {
  fr::MultisineSpec s;
  s.f_min_hz = 0.5;
  s.f_max_hz = 40.0;
  s.lines = 100;
  s.period_samples = 8192;
  s.amplitude = 1.0;
  s.periods = periods;
  s.settle_periods = 1;
  s.crest_iterations = 100;
  return s;
}

template <class Exact>
void expect_within_uncertainty(const fr::FrequencyResponse& r, Exact&& exact, std::size_t min_confident,
                               const std::string& label) {
  const UncertaintyCheck c = compare_with_uncertainty(r, exact, label);
  EXPECT_GE(c.confident.points, min_confident) << label;
  EXPECT_LT(c.confident.gain_pct, 1.0) << label;
  EXPECT_LT(c.confident.phase_deg, 1.0) << label;
  EXPECT_LE(c.outside_4_sigma, c.points / 50) << label;  // a 4σ excursion is rare; allow 2 %
}

void expect_margins_match_closed_forms(const fr::Margins& m, double f_tol, double pm_tol_deg, double gm_tol_db,
                                       const char* label) {
  ASSERT_TRUE(m.phase_margin.has_value()) << m.phase_margin_note;
  ASSERT_TRUE(m.gain_margin.has_value()) << m.gain_margin_note;
  std::printf("[margins] %-22s crossover %.4f rad/s (exact %.4f), PM %.3f° (exact %.3f°), phase crossover %.4f rad/s "
              "(exact %.4f), GM %.3f dB (exact %.3f dB)\n",
              label, m.phase_margin->omega_rad_s, omega_c, m.phase_margin->phase_margin_deg, pm_deg,
              m.gain_margin->omega_rad_s, omega_pc, m.gain_margin->gain_margin_db, gm_db);
  EXPECT_EQ(m.gain_crossovers.size(), 1u);
  EXPECT_NEAR(m.phase_margin->omega_rad_s / omega_c, 1.0, f_tol);
  EXPECT_NEAR(m.phase_margin->phase_margin_deg, pm_deg, pm_tol_deg);
  EXPECT_NEAR(m.gain_margin->omega_rad_s / omega_pc, 1.0, f_tol);
  EXPECT_NEAR(m.gain_margin->gain_margin_db, gm_db, gm_tol_db);
}

}  // namespace

TEST(Loop, ClosedFormsAreWhatTheModelGives) {
  // The closed forms against the model itself: |L(ω_c)| = 1, ∠L(ω_pc) = −180°.
  EXPECT_NEAR(std::abs(exact_loop(omega_c / (2 * pi))), 1.0, 1e-12);
  EXPECT_NEAR(std::arg(exact_loop(omega_pc / (2 * pi))) * 180.0 / pi, 180.0, 1e-9);  // −180° is +180° principal
  EXPECT_NEAR(pm_deg, 43.01, 0.01);
  EXPECT_NEAR(gm_db, 5.64, 0.01);
}

TEST(Loop, MultisineInjectionGivesTheMarginsOfTheClosedForms) {
  const fr::Multisine g(injection_spec(), t_s);
  const std::vector<double> d = samples(g);
  const LoopLog log = run_loop(d, {}, sensor_noise, 1);
  const fr::LoopBreakEstimate est = fr::loop_break_periodic(log.d, log.e, log.v, g.layout(), t_s);

  compare(est.loop_gain, exact_loop, 0.99, "loop / multisine, L");
  expect_within_uncertainty(est.loop_gain, exact_loop, 30, "loop / multisine, L");
  expect_within_uncertainty(est.complementary, exact_closed_loop, 30, "loop / multisine, T = −E/D");
  expect_within_uncertainty(est.sensitivity, [](double f) { return 1.0 / (1.0 + exact_loop(f)); }, 30,
                            "loop / multisine, S = V/D");

  expect_margins_match_closed_forms(fr::loop_margins(est.loop_gain), 0.005, 0.5, 0.1, "multisine injection");
  // The same analysis on the exact L at the same lines: what interpolation alone costs.
  const fr::FrequencyResponse model = fr::evaluate_on_grid(est.loop_gain.f_hz, exact_loop);
  expect_margins_match_closed_forms(fr::loop_margins(model), 0.001, 0.05, 0.01, "exact L on the lines");
}

TEST(Loop, SignConventionAndIdentities) {
  const fr::Multisine g(injection_spec(), t_s);
  const std::vector<double> d = samples(g);
  const LoopLog log = run_loop(d, {}, sensor_noise, 2);
  const fr::LoopBreakEstimate est = fr::loop_break_periodic(log.d, log.e, log.v, g.layout(), t_s);
  // An integrator loop has ∠L → −90° at low frequency; −S_de/S_dv, not +S_de/S_dv (which gives +90°).
  EXPECT_NEAR(est.loop_gain.phase_deg(0), -90.0 - 360.0 * est.loop_gain.f_hz[0] * t_s * (d_samples + 0.5), 2.0);
  for (std::size_t i = 0; i < est.loop_gain.size(); ++i) {
    // v = e + d line by line, so S + T = 1 and S (1 + L) = 1 hold to rounding for the estimates.
    EXPECT_NEAR(std::abs(est.sensitivity.h[i] + est.complementary.h[i] - 1.0), 0.0, 1e-9);
    EXPECT_NEAR(std::abs(est.sensitivity.h[i] * (1.0 + est.loop_gain.h[i]) - 1.0), 0.0, 1e-9);
  }
  const fr::FrequencyResponse t_from_l = fr::complementary_from_loop_gain(est.loop_gain);
  for (std::size_t i = 0; i < t_from_l.size(); ++i) EXPECT_NEAR(std::abs(t_from_l.h[i] - est.complementary.h[i]), 0.0, 1e-9);
}

TEST(Loop, OpenLoopRatioOfTheLoopSignalsIsPulledTowardMinusOne) {
  // Treating v as input and e as output (H1 from v to e) ignores that the sensor noise n drives
  // v too. With V = S(D − K N) and E = −K S (P D + N):
  //   −S_ve/S_vv = (L S_dd − K² S_nn)/(S_dd + K² S_nn),
  // which tends to −1, the critical point, where the noise dominates. The injection as
  // instrument (−S_de/S_dv) is free of that bias.
  const double sigma = 0.05;
  const fr::Multisine g(injection_spec(64), t_s);  // 64 periods: S_nn from 64 segments scatters by 1/8
  const std::vector<double> d = samples(g);
  const LoopLog log = run_loop(d, {}, sigma, 3);
  fr::WelchOptions o;
  o.segment_length = 8192;  // one period per segment, rectangular: the lines stay on bins
  o.window = fr::Window::rectangular;
  o.overlap = 0.0;
  o.detrend = fr::Detrend::none;
  const fr::H1Estimate naive = fr::h1_welch(std::span<const double>(log.v).subspan(8192),
                                            std::span<const double>(log.e).subspan(8192), t_s, o);
  const fr::LoopBreakEstimate est = fr::loop_break_periodic(log.d, log.e, log.v, g.layout(), t_s);
  // Per period and line, S_dd ∝ |D|² = (N a/2)² and S_nn ∝ N σ².
  const double n = 8192.0;
  const double s_dd = std::pow(n * g.line_amplitude() / 2.0, 2);
  const double k2_s_nn = k_gain * k_gain * n * sigma * sigma;
  double naive_worst = 0.0;
  double prediction_worst = 0.0;
  for (std::size_t k = 0; k < est.loop_gain.size() && est.loop_gain.f_hz[k] < 2.0; ++k) {
    const double f = est.loop_gain.f_hz[k];
    const std::size_t bin = g.layout().bins[k];
    ASSERT_NEAR(naive.response.f_hz[bin - 1], f, 1e-9);  // the H1 grid starts at bin 1
    const std::complex<double> naive_l = -naive.response.h[bin - 1];
    const std::complex<double> predicted = (exact_loop(f) * s_dd - k2_s_nn) / (s_dd + k2_s_nn);
    naive_worst = std::max(naive_worst, std::abs(naive_l / exact_loop(f) - 1.0));
    prediction_worst = std::max(prediction_worst, std::abs(naive_l / predicted - 1.0));
  }
  std::printf("[loop] below 2 Hz, sensor noise %.2f: naive −S_ve/S_vv off L by up to %.0f %%, off its predicted "
              "bias by up to %.0f %%\n", sigma, 100.0 * naive_worst, 100.0 * prediction_worst);
  EXPECT_GT(naive_worst, 0.3);
  EXPECT_LT(prediction_worst, 0.3);
  expect_within_uncertainty(est.loop_gain, exact_loop, 0, "loop / multisine, L, noise 0.05");
}

TEST(Loop, WelchWithNoiseInjectionAndSteppedSines) {
  {
    std::mt19937_64 rng(4);
    std::normal_distribution<double> white(0.0, 1.0);
    std::vector<double> d(600000);
    for (double& x : d) x = white(rng);
    const LoopLog log = run_loop(d, {}, sensor_noise, 5);
    fr::WelchOptions o;
    o.segment_length = 8192;
    const fr::LoopBreakEstimate est = fr::loop_break_welch(log.d, log.e, log.v, t_s, o);
    const fr::FrequencyResponse band = fr::restrict_band(est.loop_gain, 0.5, 40.0);
    compare(band, exact_loop, 0.99, "loop / Welch, white injection");
    expect_margins_match_closed_forms(fr::loop_margins(band, {.coherence_min = 0.9}), 0.01, 1.0, 0.2,
                                      "Welch, white injection");
  }
  {
    fr::SteppedSineSpec s;
    s.f_hz = log_frequencies(1.0, 30.0, 30);
    s.amplitude = 1.0;
    s.settle_s = 0.5;
    s.cycles = 20;
    const fr::SteppedSine g(s, t_s);
    const std::vector<double> d = samples(g);
    const LoopLog log = run_loop(d, {}, sensor_noise, 6);
    const fr::LoopBreakEstimate est = fr::loop_break_stepped(g, log.d, log.e, log.v);
    compare(est.loop_gain, exact_loop, 0.99, "loop / stepped sine");
    expect_within_uncertainty(est.loop_gain, exact_loop, 15, "loop / stepped sine");
    expect_margins_match_closed_forms(fr::loop_margins(est.loop_gain), 0.005, 0.5, 0.1, "stepped sine");
  }
}

TEST(Loop, ClosedLoopFromAReferenceInjection) {
  // r is injected into the force reference; the loop sees it through a prefilter F_r = r/(τ_f s + 1)
  // (ZOH), logged with noise. F is the measured force. F/F_r = L/(1 + L).
  const fr::Multisine g(injection_spec(), t_s);
  const std::vector<double> r = samples(g);
  const StateSpace<1> prefilter = zoh(first_order_lag(0.005), t_s);
  const std::vector<double> f_ref = simulate(prefilter, r);
  const LoopLog log = run_loop(std::vector<double>(r.size(), 0.0), f_ref, sensor_noise, 7);
  const auto logged = [&](double sigma, std::uint64_t seed) {
    std::vector<double> x = f_ref;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    for (double& v : x) v += noise(rng);
    return x;
  };

  // A noisy log of F_r: H1 from it is biased low by S_FrFr/(S_FrFr + S_nn); S_rF/S_rFr is not.
  const fr::ClosedLoopEstimates noisy = fr::closed_loop_periodic(r, logged(0.3, 8), log.force, g.layout(), t_s);
  double h1_low = 0.0;
  for (std::size_t i = 0; i < noisy.h1.size(); ++i) {
    h1_low = std::max(h1_low, 1.0 - std::abs(noisy.h1.h[i]) / std::abs(exact_closed_loop(noisy.h1.f_hz[i])));
  }
  std::printf("[loop] closed loop from a noisy logged reference: H1 up to %.1f %% low\n", 100.0 * h1_low);
  EXPECT_GT(h1_low, 0.04);
  expect_within_uncertainty(noisy.instrumented, exact_closed_loop, 0, "closed loop / S_rF/S_rFr, noisy F_r log");

  const fr::ClosedLoopEstimates cl = fr::closed_loop_periodic(r, logged(0.002, 9), log.force, g.layout(), t_s);
  compare(cl.instrumented, exact_closed_loop, 0.99, "closed loop / S_rF/S_rFr");
  expect_within_uncertainty(cl.instrumented, exact_closed_loop, 30, "closed loop / S_rF/S_rFr");
  compare(cl.h1, exact_closed_loop, 0.99, "closed loop / H1 F_r → F");

  // The loop-break estimate predicts the same closed loop: T = L/(1 + L).
  const fr::Multisine gd(injection_spec(), t_s);
  const std::vector<double> d = samples(gd);
  const LoopLog lb = run_loop(d, {}, sensor_noise, 10);
  const fr::FrequencyResponse t_from_l =
      fr::complementary_from_loop_gain(fr::loop_break_periodic(lb.d, lb.e, lb.v, gd.layout(), t_s).loop_gain);
  std::size_t disagree = 0;
  for (std::size_t i = 0; i < t_from_l.size(); ++i) {
    const double sd = std::sqrt(t_from_l.variance[i] + cl.instrumented.variance[i]);
    if (std::abs(t_from_l.h[i] - cl.instrumented.h[i]) > 4.0 * sd) ++disagree;
  }
  EXPECT_LE(disagree, 1u);

  // Bandwidth and peak of the measured closed loop against the model on a dense grid.
  const fr::FrequencyResponse dense = fr::evaluate_on_grid(log_frequencies(0.5, 40.0, 4000), exact_closed_loop);
  const fr::Bandwidth bw = fr::bandwidth_3db(cl.instrumented, 0.99);
  const fr::Bandwidth bw_exact = fr::bandwidth_3db(dense);
  const fr::ResonancePeak peak = fr::resonance_peak(cl.instrumented, 0.99);
  const fr::ResonancePeak peak_exact = fr::resonance_peak(dense);
  ASSERT_TRUE(bw.f_hz && bw_exact.f_hz && peak.f_hz && peak_exact.f_hz);
  std::printf("[loop] bandwidth %.3f Hz (model %.3f), peak %.3f dB at %.3f Hz (model %.3f dB at %.3f Hz)\n", *bw.f_hz,
              *bw_exact.f_hz, peak.relative_db, *peak.f_hz, peak_exact.relative_db, *peak_exact.f_hz);
  EXPECT_NEAR(*bw.f_hz / *bw_exact.f_hz, 1.0, 0.01);
  EXPECT_NEAR(peak.relative_db, peak_exact.relative_db, 0.2);
  EXPECT_NEAR(*peak.f_hz / *peak_exact.f_hz, 1.0, 0.03);
}
