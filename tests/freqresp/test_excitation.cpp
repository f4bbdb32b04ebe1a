// The excitation generators: lines on bins inside the band, the stated amplitude, periodicity,
// determinism for a seed, the crest factor of the phase choices, the chirp's sweep and the
// stepped sines' whole cycles, and the error messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <string>
#include <vector>

#include "pneuma/analysis/freqresp/excitation.hpp"
#include "pneuma/analysis/freqresp/fft.hpp"

namespace fr = pneuma::analysis;

// Counting replacement of the global allocator for this test binary, so a test can see whether
// the per-tick value() calls allocate. GCC's mismatched-new-delete check does not know that this
// pair is malloc/free on both sides.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<std::size_t> allocations{0};
}
void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

constexpr double t_s = 1e-3;

fr::MultisineSpec base_spec() {
  fr::MultisineSpec s;
  s.f_min_hz = 0.5;
  s.f_max_hz = 100.0;
  s.lines = 60;
  s.period_samples = 4096;
  s.amplitude = 2.0;
  s.periods = 3;
  s.settle_periods = 1;
  return s;
}

std::string message_of(auto&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(Multisine, LinesAreDistinctBinsInsideTheBand) {
  const fr::Multisine m(base_spec(), t_s);
  const auto bins = m.bins();
  ASSERT_GT(bins.size(), 30u);
  EXPECT_LE(bins.size(), 60u);
  EXPECT_TRUE(std::is_sorted(bins.begin(), bins.end()));
  EXPECT_EQ(std::adjacent_find(bins.begin(), bins.end()), bins.end());
  for (double f : m.line_f_hz()) {
    EXPECT_GE(f, 0.5);
    EXPECT_LE(f, 100.0);
  }
  // Log spacing: the upper lines are ratio-spaced, so the top gap is much wider than the bottom one.
  EXPECT_GT(bins[bins.size() - 1] - bins[bins.size() - 2], 10 * (bins[1] - bins[0]));
}

TEST(Multisine, PeakAmplitudeIsTheSampledPeak) {
  const fr::Multisine m(base_spec(), t_s);
  double peak = 0.0;
  for (std::int64_t n = 0; n < 4096; ++n) peak = std::max(peak, std::abs(m.value(n)));
  EXPECT_NEAR(peak, 2.0, 1e-12);
  EXPECT_NEAR(m.peak(), 2.0, 1e-12);
}

TEST(Multisine, RmsAmplitudeIsTheSampledRms) {
  fr::MultisineSpec s = base_spec();
  s.amplitude_measure = fr::AmplitudeMeasure::rms;
  s.amplitude = 0.3;
  const fr::Multisine m(s, t_s);
  double power = 0.0;
  for (std::int64_t n = 0; n < 4096; ++n) power += m.value(n) * m.value(n);
  EXPECT_NEAR(std::sqrt(power / 4096.0), 0.3, 1e-12);
  // Each cosine of amplitude a carries a²/2: rms² = K a²/2.
  EXPECT_NEAR(m.line_amplitude(), 0.3 / std::sqrt(double(m.bins().size()) / 2.0), 1e-12);
}

TEST(Multisine, SpectrumHoldsOnlyTheLinesWithTheLineAmplitude) {
  const fr::Multisine m(base_spec(), t_s);
  std::vector<double> period(4096);
  m.fill(period);
  const auto X = fr::real_dft(period);
  std::vector<bool> excited(X.size(), false);
  for (std::size_t b : m.bins()) excited[b] = true;
  for (std::size_t k = 0; k < X.size(); ++k) {
    const double expected = excited[k] ? 4096.0 * m.line_amplitude() / 2.0 : 0.0;
    EXPECT_NEAR(std::abs(X[k]), expected, 1e-9) << k;
  }
}

TEST(Multisine, IsPeriodicInsideTheRecordAndZeroOutside) {
  const fr::Multisine m(base_spec(), t_s);
  EXPECT_EQ(m.total_samples(), 4u * 4096u);
  for (std::int64_t n : {0, 17, 4095}) {
    EXPECT_DOUBLE_EQ(m.value(n), m.value(n + 4096));
    EXPECT_DOUBLE_EQ(m.value(n), m.value(n + 3 * 4096));
  }
  EXPECT_EQ(m.value(-1), 0.0);
  EXPECT_EQ(m.value(4 * 4096), 0.0);
  const fr::PeriodicLayout l = m.layout();
  EXPECT_EQ(l.period_samples, 4096u);
  EXPECT_EQ(l.settle_periods, 1u);
  EXPECT_EQ(l.periods, 3u);
}

TEST(Multisine, RandomPhasesAreDeterministicForASeed) {
  fr::MultisineSpec s = base_spec();
  s.phases = fr::MultisinePhases::random;
  s.seed = 42;
  const fr::Multisine a(s, t_s);
  const fr::Multisine b(s, t_s);
  s.seed = 43;
  const fr::Multisine c(s, t_s);
  for (std::size_t k = 0; k < a.phases_rad().size(); ++k) EXPECT_EQ(a.phases_rad()[k], b.phases_rad()[k]);
  EXPECT_NE(a.phases_rad()[3], c.phases_rad()[3]);
  for (std::int64_t n = 0; n < 100; ++n) EXPECT_EQ(a.value(n), b.value(n));
}

TEST(Multisine, SchroederPhasesLowerTheCrestFactorOfDenseLines) {
  // 100 consecutive bins: Schroeder's classic case. Random phases give a near-Gaussian signal.
  fr::MultisineSpec s = base_spec();
  s.f_min_hz = 1.0 / 4.096;
  s.f_max_hz = 100.0 / 4.096;
  s.lines = 2000;  // log-spaced, rounded and merged: every bin 1 … 100
  const fr::Multisine schroeder(s, t_s);
  ASSERT_EQ(schroeder.bins().size(), 100u);
  double random_mean = 0.0;
  s.phases = fr::MultisinePhases::random;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    s.seed = seed;
    random_mean += fr::Multisine(s, t_s).crest_factor() / 10.0;
  }
  std::printf("[crest] 100 consecutive lines: Schroeder %.3f, random phases (mean of 10) %.3f\n",
              schroeder.crest_factor(), random_mean);
  EXPECT_LT(schroeder.crest_factor(), 1.9);
  EXPECT_GT(random_mean, 2.8);
}

TEST(Multisine, ClippingIterationsLowerTheCrestFactorOfLogSpacedLines) {
  fr::MultisineSpec s = base_spec();
  const fr::Multisine plain(s, t_s);
  s.crest_iterations = 100;
  const fr::Multisine reduced(s, t_s);
  std::printf("[crest] %zu log-spaced lines: Schroeder %.3f, after 100 clipping iterations %.3f\n",
              plain.bins().size(), plain.crest_factor(), reduced.crest_factor());
  EXPECT_LT(reduced.crest_factor(), 0.8 * plain.crest_factor());
  EXPECT_NEAR(reduced.peak(), 2.0, 1e-12);
  // The amplitudes stay equal: only the phases change.
  std::vector<double> period(4096);
  reduced.fill(period);
  const auto X = fr::real_dft(period);
  for (std::size_t b : reduced.bins()) EXPECT_NEAR(std::abs(X[b]), 2048.0 * reduced.line_amplitude(), 1e-9);
}

TEST(Multisine, ErrorsNameTheLimit) {
  fr::MultisineSpec s = base_spec();
  s.f_max_hz = 600.0;
  const std::string nyquist = message_of([&] { fr::Multisine m(s, t_s); });
  EXPECT_TRUE(contains(nyquist, "[0.5, 600] Hz")) << nyquist;
  EXPECT_TRUE(contains(nyquist, "Nyquist = 500 Hz")) << nyquist;

  s = base_spec();
  s.f_min_hz = 0.01;
  s.f_max_hz = 0.2;
  const std::string resolution = message_of([&] { fr::Multisine m(s, t_s); });
  EXPECT_TRUE(contains(resolution, "holds no DFT bin")) << resolution;

  s = base_spec();
  s.periods = 1;
  const std::string periods = message_of([&] { fr::Multisine m(s, t_s); });
  EXPECT_TRUE(contains(periods, "too few")) << periods;
}

TEST(LogChirp, SweepsTheBandAndEndsAtZero) {
  fr::LogChirpSpec s;
  s.f_min_hz = 1.0;
  s.f_max_hz = 50.0;
  s.duration_s = 10.0;
  s.amplitude = 0.5;
  s.rest_s = 1.0;
  s.repeats = 2;
  const fr::LogChirp c(s, t_s);
  EXPECT_NEAR(c.duration_s(), 10.0, 0.05);
  EXPECT_NEAR(c.frequency_hz(0.0), 1.0, 1e-12);
  EXPECT_NEAR(c.frequency_hz(c.duration_s()), 50.0, 1e-9);
  // Zero crossings: twice the cycle count 2π∫f dt = D (f_max − f_min)/ln(f_max/f_min).
  const double cycles = c.duration_s() * 49.0 / std::log(50.0);
  int crossings = 0;
  for (std::int64_t n = 1; n < static_cast<std::int64_t>(c.sweep_samples()); ++n) {
    if ((c.value(n - 1) < 0.0) != (c.value(n) < 0.0)) ++crossings;
  }
  EXPECT_NEAR(crossings, 2.0 * cycles, 2.0);
  EXPECT_LT(std::abs(c.value(static_cast<std::int64_t>(c.sweep_samples()) - 1)), 0.5 * 2.0 * std::numbers::pi * 50.0 * t_s);
  EXPECT_EQ(c.value(static_cast<std::int64_t>(c.sweep_samples()) + 10), 0.0);  // the rest
  EXPECT_EQ(c.value(static_cast<std::int64_t>(c.block_samples())), c.value(0));
  double peak = 0.0;
  for (std::int64_t n = 0; n < static_cast<std::int64_t>(c.total_samples()); ++n) peak = std::max(peak, std::abs(c.value(n)));
  EXPECT_NEAR(peak, 0.5, 1e-3);
  EXPECT_THROW(fr::LogChirp(fr::LogChirpSpec{1.0, 500.0, 10.0, 1.0, 0.0, 1, 0}, t_s), std::invalid_argument);
}

TEST(SteppedSine, EachStepHoldsWholeCyclesAndThePhaseRunsOn) {
  fr::SteppedSineSpec s;
  s.f_hz = {1.0, 3.3, 17.0, 123.4};
  s.amplitude = 1.5;
  s.settle_s = 0.25;
  s.cycles = 7;
  const fr::SteppedSine st(s, t_s);
  ASSERT_EQ(st.steps().size(), 4u);
  std::int64_t expected_start = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const fr::SineStep& step = st.steps()[i];
    EXPECT_NEAR(step.f_hz * double(step.measure_samples) * t_s, 7.0, 1e-12);
    EXPECT_NEAR(step.f_hz / s.f_hz[i], 1.0, 0.01);
    EXPECT_EQ(step.start, expected_start);
    EXPECT_EQ(step.measure_start, step.start + 250);
    expected_start = step.measure_start + static_cast<std::int64_t>(step.measure_samples);
    if (i > 0) {
      // No jump at the boundary beyond one sample's worth of the faster sine.
      const double jump = std::abs(st.value(step.start) - st.value(step.start - 1));
      EXPECT_LT(jump, 1.5 * 2.0 * std::numbers::pi * std::max(step.f_hz, st.steps()[i - 1].f_hz) * t_s);
    }
  }
  EXPECT_EQ(st.total_samples(), static_cast<std::size_t>(expected_start));
  EXPECT_EQ(st.value(expected_start), 0.0);
  const std::string msg = message_of([&] { fr::SteppedSine x(fr::SteppedSineSpec{{10.0, 700.0}, 1.0, 0.1, 5}, t_s); });
  EXPECT_TRUE(contains(msg, "700 Hz")) << msg;
  EXPECT_TRUE(contains(msg, "Nyquist = 500 Hz")) << msg;
}

TEST(Excitation, VariantDispatchesToTheGenerator) {
  const fr::Excitation e = fr::Multisine(base_spec(), t_s);
  const auto& m = std::get<fr::Multisine>(e);
  for (std::int64_t n : {0, 5, 999}) EXPECT_EQ(fr::excitation_value(e, n), m.value(n));
  EXPECT_EQ(fr::excitation_samples(e), m.total_samples());
  EXPECT_EQ(fr::describe(e).kind, "multisine");
}

TEST(Excitation, ValueDoesNotAllocate) {
  fr::SteppedSineSpec steps;
  steps.f_hz = {1.0, 2.0, 5.0, 10.0};
  const fr::Excitation all[] = {fr::Multisine(base_spec(), t_s),
                                fr::LogChirp(fr::LogChirpSpec{1.0, 50.0, 5.0, 1.0, 0.5, 2, 0}, t_s),
                                fr::SteppedSine(steps, t_s)};
  const std::size_t before = allocations.load();
  {
    std::vector<double>* volatile probe = new std::vector<double>(10);  // volatile: not elided
    delete probe;
  }
  ASSERT_GT(allocations.load(), before) << "the counting allocator is not in use";
  const std::size_t counted = allocations.load();
  double sum = 0.0;
  for (const fr::Excitation& e : all) {
    for (std::int64_t n = 0; n < 20000; ++n) sum += fr::excitation_value(e, n);
  }
  EXPECT_EQ(allocations.load(), counted);
  EXPECT_TRUE(std::isfinite(sum));
}
