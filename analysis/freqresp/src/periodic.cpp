#include "pneuma/analysis/freqresp/periodic.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "line_spectra.hpp"

namespace pneuma::analysis {

namespace {

void check_input_excited(const Eigen::VectorXcd& u_mean, const Eigen::VectorXd& u_variance,
                         const PeriodicLayout& layout) {
  // A line whose mean input is buried in its own period-to-period scatter is not excited.
  for (Eigen::Index k = 0; k < u_mean.size(); ++k) {
    const double power = std::norm(u_mean(k));
    if (!(power > 0.0) || power < 1e-6 * u_variance(k)) {
      throw std::invalid_argument("periodic estimate: bin " + std::to_string(layout.bins[static_cast<std::size_t>(k)]) +
                                  " is not excited in the input (check the layout against the excitation)");
    }
  }
}

}  // namespace

PeriodicEstimate periodic_response(std::span<const double> u, std::span<const double> y, const PeriodicLayout& layout,
                                   double sample_period_s) {
  const std::span<const double> ys[] = {y};
  return std::move(periodic_responses(u, ys, layout, sample_period_s).front());
}

std::vector<PeriodicEstimate> periodic_responses(std::span<const double> u,
                                                 std::span<const std::span<const double>> ys,
                                                 const PeriodicLayout& layout, double sample_period_s) {
  if (!(sample_period_s > 0.0)) throw std::invalid_argument("periodic estimate: the sample period must be positive");
  detail::check_layout(layout, u.size(), "u");
  for (std::size_t i = 0; i < ys.size(); ++i) detail::check_layout(layout, ys[i].size(), ("y" + std::to_string(i)).c_str());

  const Eigen::MatrixXcd u_lines = detail::line_spectra(u, layout);
  const Eigen::VectorXcd u_mean = detail::period_mean(u_lines);
  const Eigen::VectorXd u_var = detail::period_variance(u_lines);
  check_input_excited(u_mean, u_var, layout);
  const std::vector<double> f_hz = detail::line_frequencies(layout, sample_period_s);

  std::vector<PeriodicEstimate> out;
  for (std::span<const double> y : ys) {
    const Eigen::MatrixXcd y_lines = detail::line_spectra(y, layout);
    PeriodicEstimate e;
    e.response = detail::ratio_of_means(y_lines, u_lines, f_hz);
    const Eigen::VectorXd g = detail::period_coherence(u_lines, y_lines);
    e.response.coherence.assign(g.data(), g.data() + g.size());
    const Eigen::VectorXcd y_mean = detail::period_mean(y_lines);
    const Eigen::VectorXd y_var = detail::period_variance(y_lines);
    e.u_mean.assign(u_mean.data(), u_mean.data() + u_mean.size());
    e.y_mean.assign(y_mean.data(), y_mean.data() + y_mean.size());
    e.u_variance.assign(u_var.data(), u_var.data() + u_var.size());
    e.y_variance.assign(y_var.data(), y_var.data() + y_var.size());
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace pneuma::analysis
