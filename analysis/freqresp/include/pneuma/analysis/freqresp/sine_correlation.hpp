// Stepped-sine estimation by single-bin DFT (correlation) over the measured whole cycles of
// each step: c = (2/M) Σ_{m=0}^{M−1} x[n₀+m] e^{−j2π f m T}, so x ≈ |c| cos(2πf mT + arg c).
#pragma once

#include <complex>
#include <span>
#include <vector>

#include "pneuma/analysis/freqresp/frequency_response.hpp"
#include "pneuma/analysis/freqresp/stepped_sine.hpp"

namespace pneuma::analysis {

/// The correlation coefficient c of x (all of it is the window) at f_hz.
std::complex<double> sine_coefficient(std::span<const double> x, double f_hz, double sample_period_s);

/// The sinusoid at f_hz in a window: coefficient c, the fraction |c|²/2 / var of the window's
/// variance (mean removed) that it carries, and the variance left after it.
struct SineFit {
  std::complex<double> c;
  double fraction;
  double residual_variance;
};
SineFit fit_sine(std::span<const double> x, double f_hz, double sample_period_s);

struct SteppedEstimate {
  /// One point per step, sorted by frequency: h = c_y / c_u; coherence = product of the
  /// sinusoid fractions of u and y (1 for a noise-free linear response, SNR/(1+SNR) with output
  /// noise); variance = |H|² (4 r_y /(M |c_y|²) + 4 r_u /(M |c_u|²)) with r the residual
  /// variance after the sinusoid, treated as white.
  FrequencyResponse response;
  std::vector<std::complex<double>> u_coefficient;
  std::vector<std::complex<double>> y_coefficient;
};

/// Throws std::invalid_argument when u or y is shorter than the stepped-sine record.
SteppedEstimate stepped_sine_response(const SteppedSine& excitation, std::span<const double> u,
                                      std::span<const double> y);

}  // namespace pneuma::analysis
