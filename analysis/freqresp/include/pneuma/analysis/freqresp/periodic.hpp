// Estimation from a periodic excitation: per excited line, the DFT of each period after the
// settle periods, averaged over the periods, H = Ȳ/Ū (Pintelon & Schoukens 2012, ch. 2:
// sample means over periods and their sample variances).
#pragma once

#include <complex>
#include <cstddef>
#include <span>
#include <vector>

#include "pneuma/analysis/freqresp/frequency_response.hpp"

namespace pneuma::analysis {

/// Where the periods and lines are in a record: period p (0-based, after the settle) occupies
/// samples first_sample + (settle_periods + p) N … + N − 1; the lines are the DFT bins b_k.
struct PeriodicLayout {
  std::size_t period_samples = 0;  ///< N
  std::size_t settle_periods = 0;
  std::size_t periods = 0;         ///< averaged periods (≥ 2)
  std::vector<std::size_t> bins;   ///< excited bins, increasing, in 1 … N/2
  std::size_t first_sample = 0;    ///< index in the record of the excitation's sample 0
};

struct PeriodicEstimate {
  /// h = Ȳ/Ū; coherence = |Σ_p U_p* Y_p|² / (Σ|U_p|² Σ|Y_p|²) (Welch, rectangular window,
  /// segment = period); variance = first-order variance of the ratio of the two sample means,
  /// |H|²/P (σ²_Y/|Ȳ|² + σ²_U/|Ū|² − 2 Re(σ²_YU/(Ȳ Ū*))) (Pintelon & Schoukens 2012, ch. 2).
  FrequencyResponse response;
  std::vector<std::complex<double>> u_mean;  ///< Ū at each line (unscaled DFT of one period)
  std::vector<std::complex<double>> y_mean;  ///< Ȳ
  std::vector<double> u_variance;            ///< σ²_U = Σ|U_p − Ū|²/(P−1), one period
  std::vector<double> y_variance;            ///< σ²_Y
};

/// Throws std::invalid_argument when the record is too short for the layout, when fewer than
/// 2 periods are averaged, or when a bin is outside 1 … N/2 or not excited in u.
PeriodicEstimate periodic_response(std::span<const double> u, std::span<const double> y,
                                   const PeriodicLayout& layout, double sample_period_s);

/// One estimate per output signal, all against the same input u.
std::vector<PeriodicEstimate> periodic_responses(std::span<const double> u,
                                                 std::span<const std::span<const double>> ys,
                                                 const PeriodicLayout& layout, double sample_period_s);

}  // namespace pneuma::analysis
