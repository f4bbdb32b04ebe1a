#include "pneuma/ident/statistics.hpp"

#include "pneuma/ident/result.hpp"

#include <cmath>

namespace pneuma::ident {

double fit_percent(std::span<const double> y, std::span<const double> yhat) {
  if (y.empty()) return std::nan("");
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    num += (y[i] - yhat[i]) * (y[i] - yhat[i]);
    den += (y[i] - mean) * (y[i] - mean);
  }
  return den > 0.0 ? 100.0 * (1.0 - std::sqrt(num / den)) : std::nan("");
}

double rms(std::span<const double> x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return x.empty() ? 0.0 : std::sqrt(s / static_cast<double>(x.size()));
}

Whiteness residual_whiteness(std::span<const double> e, int max_lag) {
  Whiteness w;
  const std::size_t n = e.size();
  if (n < 2) return w;
  double mean = 0.0;
  for (double v : e) mean += v;
  mean /= static_cast<double>(n);
  const int lags = std::min<int>(max_lag, static_cast<int>(n) - 1);
  w.acf.assign(lags + 1, 0.0);
  for (int k = 0; k <= lags; ++k) {
    double s = 0.0;
    for (std::size_t i = static_cast<std::size_t>(k); i < n; ++i) s += (e[i] - mean) * (e[i - k] - mean);
    w.acf[k] = s;
  }
  const double r0 = w.acf[0];
  for (double& v : w.acf) v = r0 > 0.0 ? v / r0 : 0.0;
  w.band = 2.576 / std::sqrt(static_cast<double>(n));
  for (int k = 1; k <= lags; ++k) w.outside += std::abs(w.acf[k]) > w.band ? 1 : 0;
  return w;
}

void set_fit_quality(FitResult& r, std::span<const double> y_est, std::span<const double> m_est,
                     std::span<const double> y_val, std::span<const double> m_val,
                     std::span<const double> residual, int acf_lags) {
  r.fit_estimation = fit_percent(y_est, m_est);
  r.fit_validation = y_val.empty() ? kNaN : fit_percent(y_val, m_val);
  r.n_estimation = y_est.size();
  r.n_validation = y_val.size();
  r.residual_std = rms(residual);
  r.whiteness = residual_whiteness(residual, acf_lags);
}

}  // namespace pneuma::ident
