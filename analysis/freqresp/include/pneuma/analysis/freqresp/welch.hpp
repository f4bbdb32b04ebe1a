// Welch-averaged auto and cross spectra and the H1 estimate (Bendat & Piersol, Random Data,
// 4th ed. 2010, ch. 9). Conventions are scipy.signal.csd's: S_xy = conj(X) Y, one-sided
// density in unit_x·unit_y/Hz, S_xy = 2 Σ_segments conj(X_s) Y_s / (K f_s Σ w²) except at DC and
// Nyquist (not doubled), each segment's mean removed before the window (detrend "constant").
#pragma once

#include <complex>
#include <cstddef>
#include <span>
#include <vector>

#include "pneuma/analysis/freqresp/frequency_response.hpp"
#include "pneuma/analysis/freqresp/window.hpp"

namespace pneuma::analysis {

enum class Detrend { none, mean };

struct WelchOptions {
  std::size_t segment_length = 0;  ///< samples per segment (the DFT length)
  double overlap = 0.5;            ///< fraction of a segment shared with the next, in [0, 1)
  Window window = Window::hann;
  Detrend detrend = Detrend::mean;
};

/// All auto and cross spectra of a set of equally long signals, on bins 0 … N/2.
struct CrossSpectra {
  std::vector<double> f_hz;
  std::size_t signals = 0;
  std::size_t segments = 0;
  std::vector<std::vector<std::complex<double>>> s;  ///< s[i * signals + j][k] = S_ij(f_k)

  const std::vector<std::complex<double>>& operator()(std::size_t i, std::size_t j) const {
    return s[i * signals + j];
  }
};

/// Throws std::invalid_argument for signals of different lengths, a segment longer than the
/// record, fewer than 2 segments (coherence would be 1 by construction) or overlap outside [0, 1).
CrossSpectra cross_spectra(std::span<const std::span<const double>> signals, double sample_period_s,
                           const WelchOptions& options);

struct H1Estimate {
  /// Bins 1 … ⌈N/2⌉ − 1 (DC and Nyquist left out): h = S_uy/S_uu, coherence
  /// γ² = |S_uy|²/(S_uu S_yy), variance ≈ |H|² (1 − γ²)/(γ² K) for K segments (Bendat & Piersol
  /// 2010, ch. 9: normalised random errors of gain and of phase, each (1 − γ²)^½ / (|γ| (2K)^½);
  /// K counts overlapping segments as independent, so this is optimistic for large overlap).
  FrequencyResponse response;
  std::vector<double> suu;
  std::vector<double> syy;
  std::vector<std::complex<double>> suy;
  std::size_t segments = 0;
};

H1Estimate h1_welch(std::span<const double> u, std::span<const double> y, double sample_period_s,
                    std::size_t segment_length, double overlap = 0.5, Window window = Window::hann);
H1Estimate h1_welch(std::span<const double> u, std::span<const double> y, double sample_period_s,
                    const WelchOptions& options);

}  // namespace pneuma::analysis
