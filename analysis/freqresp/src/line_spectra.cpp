#include "line_spectra.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "pneuma/analysis/freqresp/fft.hpp"

namespace pneuma::analysis::detail {

void check_layout(const PeriodicLayout& layout, std::size_t record_samples, const char* signal) {
  const std::size_t n = layout.period_samples;
  if (n < 4) {
    throw std::invalid_argument("periodic estimate: a period of " + std::to_string(n) + " samples is too short");
  }
  if (layout.periods < 2) {
    throw std::invalid_argument("periodic estimate: " + std::to_string(layout.periods) +
                                " period(s) averaged is too few; the period-to-period variance and coherence need "
                                "at least 2 (record more periods)");
  }
  if (layout.bins.empty()) throw std::invalid_argument("periodic estimate: the layout lists no excited bin");
  for (std::size_t k = 0; k < layout.bins.size(); ++k) {
    const std::size_t b = layout.bins[k];
    if (b == 0 || b > n / 2 || (k > 0 && b <= layout.bins[k - 1])) {
      throw std::invalid_argument("periodic estimate: bins must be increasing and within 1 … " + std::to_string(n / 2) +
                                  " for a period of " + std::to_string(n) + " samples; bin " + std::to_string(b) +
                                  " is not");
    }
  }
  const std::size_t needed = layout.first_sample + (layout.settle_periods + layout.periods) * n;
  if (record_samples < needed) {
    const std::size_t available = record_samples > layout.first_sample ? (record_samples - layout.first_sample) / n : 0;
    throw std::invalid_argument("periodic estimate: signal " + std::string(signal) + " has " +
                                std::to_string(record_samples) + " samples, but " +
                                std::to_string(layout.settle_periods) + " settle + " + std::to_string(layout.periods) +
                                " measured periods of " + std::to_string(n) + " samples from sample " +
                                std::to_string(layout.first_sample) + " need " + std::to_string(needed) + " (it holds " +
                                std::to_string(available) + " whole periods)");
  }
}

Eigen::MatrixXcd line_spectra(std::span<const double> x, const PeriodicLayout& layout) {
  const std::size_t n = layout.period_samples;
  RealDft dft(n);
  std::vector<std::complex<double>> bins(dft.bins());
  Eigen::MatrixXcd out(static_cast<Eigen::Index>(layout.periods), static_cast<Eigen::Index>(layout.bins.size()));
  for (std::size_t p = 0; p < layout.periods; ++p) {
    const std::size_t start = layout.first_sample + (layout.settle_periods + p) * n;
    dft.transform(x.subspan(start, n), bins);
    for (std::size_t k = 0; k < layout.bins.size(); ++k) {
      out(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(k)) = bins[layout.bins[k]];
    }
  }
  return out;
}

std::vector<double> line_frequencies(const PeriodicLayout& layout, double sample_period_s) {
  std::vector<double> f;
  const double record_s = static_cast<double>(layout.period_samples) * sample_period_s;
  for (std::size_t b : layout.bins) f.push_back(static_cast<double>(b) / record_s);
  return f;
}

Eigen::VectorXcd period_mean(const Eigen::MatrixXcd& x) { return x.colwise().mean().transpose(); }

Eigen::VectorXd period_variance(const Eigen::MatrixXcd& x) {
  const Eigen::RowVectorXcd mean = x.colwise().mean();
  return ((x.rowwise() - mean).cwiseAbs2().colwise().sum() / static_cast<double>(x.rows() - 1)).transpose();
}

FrequencyResponse ratio_of_means(const Eigen::MatrixXcd& numerator, const Eigen::MatrixXcd& denominator,
                                 const std::vector<double>& f_hz, double sign) {
  const Eigen::Index periods = numerator.rows();
  const Eigen::RowVectorXcd b_mean = numerator.colwise().mean();
  const Eigen::RowVectorXcd a_mean = denominator.colwise().mean();
  const Eigen::MatrixXcd db = numerator.rowwise() - b_mean;
  const Eigen::MatrixXcd da = denominator.rowwise() - a_mean;
  FrequencyResponse r;
  r.f_hz = f_hz;
  for (Eigen::Index k = 0; k < numerator.cols(); ++k) {
    const std::complex<double> b = b_mean(k);
    const std::complex<double> a = a_mean(k);
    const std::complex<double> ratio = sign * b / a;
    const double scale = 1.0 / static_cast<double>(periods - 1);
    const double var_b = db.col(k).squaredNorm() * scale;
    const double var_a = da.col(k).squaredNorm() * scale;
    // σ²_BA = Σ (B_p − B̄)(A_p − Ā)* / (P − 1).
    const std::complex<double> cov_ba = da.col(k).dot(db.col(k)) * scale;
    const double rel = var_b / std::norm(b) + var_a / std::norm(a) - 2.0 * std::real(cov_ba / (b * std::conj(a)));
    r.h.push_back(ratio);
    r.variance.push_back(std::max(0.0, std::norm(ratio) * rel / static_cast<double>(periods)));
  }
  return r;
}

Eigen::VectorXd period_coherence(const Eigen::MatrixXcd& reference, const Eigen::MatrixXcd& x) {
  Eigen::VectorXd g(x.cols());
  for (Eigen::Index k = 0; k < x.cols(); ++k) {
    // Eigen's dot conjugates its first argument: Σ R_p* X_p.
    const std::complex<double> cross = reference.col(k).dot(x.col(k));
    const double denom = reference.col(k).squaredNorm() * x.col(k).squaredNorm();
    g(k) = denom > 0.0 ? std::norm(cross) / denom : 0.0;
  }
  return g;
}

}  // namespace pneuma::analysis::detail
