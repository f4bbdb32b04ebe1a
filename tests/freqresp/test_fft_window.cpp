// The DFT's sign and scaling, the window, and the Welch density scaling (a factor 2 lost in the
// one-sided spectrum, or a missing 1/f_s, fails here).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "pneuma/analysis/freqresp/fft.hpp"
#include "pneuma/analysis/freqresp/welch.hpp"
#include "pneuma/analysis/freqresp/window.hpp"

namespace fr = pneuma::analysis;
using std::numbers::pi;

namespace {

std::vector<std::complex<double>> naive_dft(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<std::complex<double>> out(n / 2 + 1);
  for (std::size_t k = 0; k < out.size(); ++k) {
    for (std::size_t m = 0; m < n; ++m) out[k] += x[m] * std::polar(1.0, -2.0 * pi * double((k * m) % n) / double(n));
  }
  return out;
}

std::vector<double> white_noise(std::size_t n, double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> x(n);
  for (double& v : x) v = g(rng);
  return x;
}

}  // namespace

TEST(Fft, MatchesTheDefinitionForEvenOddAndPrimeLengths) {
  for (std::size_t n : {2u, 7u, 16u, 97u, 1000u, 1009u}) {
    const std::vector<double> x = white_noise(n, 1.0, static_cast<unsigned>(n));
    const auto fast = fr::real_dft(x);
    const auto slow = naive_dft(x);
    ASSERT_EQ(fast.size(), slow.size());
    for (std::size_t k = 0; k < fast.size(); ++k) EXPECT_NEAR(std::abs(fast[k] - slow[k]), 0.0, 1e-9 * double(n)) << n;
  }
}

TEST(Fft, SignConventionPutsACosinePhaseOnItsBin) {
  // cos(2π·3n/N + 0.3) has X[3] = (N/2) e^{+j0.3} with the e^{−j2πkn/N} kernel.
  const std::size_t n = 64;
  std::vector<double> x(n);
  for (std::size_t m = 0; m < n; ++m) x[m] = std::cos(2.0 * pi * 3.0 * double(m) / double(n) + 0.3);
  const auto X = fr::real_dft(x);
  EXPECT_NEAR(std::abs(X[3]), n / 2.0, 1e-9);
  EXPECT_NEAR(std::arg(X[3]), 0.3, 1e-12);
  EXPECT_NEAR(std::abs(X[2]), 0.0, 1e-9);
}

TEST(Fft, InverseUndoesTransform) {
  for (std::size_t n : {8u, 15u, 1024u}) {
    const std::vector<double> x = white_noise(n, 1.0, 3);
    fr::RealDft dft(n);
    std::vector<std::complex<double>> X(dft.bins());
    dft.transform(x, X);
    std::vector<double> back(n);
    dft.inverse(X, back);
    for (std::size_t m = 0; m < n; ++m) EXPECT_NEAR(back[m], x[m], 1e-12);
  }
}

TEST(Window, HannIsThePeriodicForm) {
  const auto w = fr::make_window(fr::Window::hann, 8);
  EXPECT_DOUBLE_EQ(w[0], 0.0);
  EXPECT_NEAR(w[4], 1.0, 1e-15);
  EXPECT_NEAR(w[2], 0.5, 1e-15);
  double sum = 0.0;
  for (double v : w) sum += v;
  EXPECT_NEAR(sum, 4.0, 1e-12);
}

TEST(Welch, WhiteNoiseDensityIntegratesToTheVariance) {
  // One-sided density of white noise is 2σ²T; its integral over [0, f_s/2] is σ².
  const double t_s = 1e-3;
  const double sigma = 0.7;
  const std::vector<double> x = white_noise(1 << 18, sigma, 11);
  const std::span<const double> s[] = {x};
  fr::WelchOptions o;
  o.segment_length = 1024;
  const fr::CrossSpectra cs = fr::cross_spectra(s, t_s, o);
  const double df = cs.f_hz[1];
  double integral = 0.0;
  double mid_band = 0.0;
  std::size_t mid_count = 0;
  for (std::size_t k = 0; k < cs.f_hz.size(); ++k) {
    integral += cs(0, 0)[k].real() * df;
    if (k > 10 && k + 10 < cs.f_hz.size()) {
      mid_band += cs(0, 0)[k].real();
      ++mid_count;
    }
  }
  EXPECT_NEAR(integral / (sigma * sigma), 1.0, 0.02);
  EXPECT_NEAR(mid_band / double(mid_count) / (2.0 * sigma * sigma * t_s), 1.0, 0.02);
}

TEST(Welch, SinePowerIsHalfTheSquaredAmplitude) {
  const double t_s = 1e-3;
  const std::size_t seg = 1000;
  const double amp = 2.5;
  const double f0 = 50.0;  // bin 50 of a 1000-sample segment
  std::vector<double> x(20 * seg);
  for (std::size_t n = 0; n < x.size(); ++n) x[n] = amp * std::cos(2.0 * pi * f0 * double(n) * t_s + 1.0);
  const std::span<const double> s[] = {x};
  for (fr::Window w : {fr::Window::rectangular, fr::Window::hann}) {
    fr::WelchOptions o;
    o.segment_length = seg;
    o.window = w;
    const fr::CrossSpectra cs = fr::cross_spectra(s, t_s, o);
    double power = 0.0;
    for (std::size_t k = 45; k <= 55; ++k) power += cs(0, 0)[k].real() * cs.f_hz[1];
    EXPECT_NEAR(power, amp * amp / 2.0, 1e-9) << fr::to_string(w);
  }
}

TEST(Welch, CrossSpectrumIsConjXTimesY) {
  // y lags x by one sample: arg S_xy = −ωT (scipy.signal.csd's convention).
  const double t_s = 1e-3;
  const std::vector<double> x = white_noise(1 << 16, 1.0, 5);
  std::vector<double> y(x.size(), 0.0);
  for (std::size_t n = 1; n < x.size(); ++n) y[n] = x[n - 1];
  const fr::H1Estimate e = fr::h1_welch(x, y, t_s, 512);
  for (std::size_t i = 5; i < e.response.size(); i += 37) {
    EXPECT_NEAR(std::arg(e.suy[i]), -2.0 * pi * e.response.f_hz[i] * t_s, 0.02) << e.response.f_hz[i];
  }
}

TEST(Welch, RejectsASegmentLongerThanTheRecord) {
  const std::vector<double> x(1000, 0.0);
  try {
    fr::h1_welch(x, x, 1e-3, 2048);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("longer than the record of 1000 samples"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fr::h1_welch(x, x, 1e-3, 1000), std::invalid_argument);  // one segment: no coherence
  EXPECT_THROW(fr::h1_welch(x, x, 1e-3, 100, 1.0), std::invalid_argument);
}
