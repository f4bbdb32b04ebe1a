// Per-period DFT lines and the statistics of ratios of their means, shared by the periodic
// estimators (periodic.cpp, loop_break.cpp).
#pragma once

#include <complex>
#include <cstddef>
#include <span>

#include <Eigen/Core>

#include "pneuma/analysis/freqresp/frequency_response.hpp"
#include "pneuma/analysis/freqresp/periodic.hpp"

namespace pneuma::analysis::detail {

/// Throws std::invalid_argument when a record of record_samples cannot hold the layout.
void check_layout(const PeriodicLayout& layout, std::size_t record_samples, const char* signal);

/// Row p, column k: the unscaled DFT of measured period p at bin b_k.
Eigen::MatrixXcd line_spectra(std::span<const double> x, const PeriodicLayout& layout);

/// Line frequencies b_k / (N T).
std::vector<double> line_frequencies(const PeriodicLayout& layout, double sample_period_s);

/// Mean over periods, column by column.
Eigen::VectorXcd period_mean(const Eigen::MatrixXcd& x);

/// Sample variance Σ_p |X_p − X̄|²/(P − 1), column by column.
Eigen::VectorXd period_variance(const Eigen::MatrixXcd& x);

/// Ratio of means R = (sign) B̄/Ā at every line and its first-order variance
/// |R|²/P (σ²_B/|B̄|² + σ²_A/|Ā|² − 2 Re(σ²_BA/(B̄ Ā*))).
FrequencyResponse ratio_of_means(const Eigen::MatrixXcd& numerator, const Eigen::MatrixXcd& denominator,
                                 const std::vector<double>& f_hz, double sign = 1.0);

/// |Σ_p R_p* X_p|² / (Σ|R_p|² Σ|X_p|²) per line: Welch coherence with a rectangular window and
/// segment = period.
Eigen::VectorXd period_coherence(const Eigen::MatrixXcd& reference, const Eigen::MatrixXcd& x);

}  // namespace pneuma::analysis::detail
