#include "pneuma/ident/statistics.hpp"

#include "pneuma/ident/result.hpp"

#include <cmath>
#include <cstdio>
#include <string>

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

void judge_fit(FitResult& r, double min_fit) {
  r.rejected.clear();
  if (r.termination == "FAILURE") {
    r.rejected = "the solver failed";
    for (const auto& w : r.warnings)
      if (w.rfind("the solver failed", 0) == 0) r.rejected = w;
    while (!r.rejected.empty() && (r.rejected.back() == '.' || r.rejected.back() == ' ')) r.rejected.pop_back();
    return;
  }
  for (const auto& p : r.params)
    if (!std::isfinite(p.value)) {
      r.rejected = "parameter " + p.name + " is not finite";
      return;
    }
  if (!std::isfinite(r.final_cost)) {
    r.rejected = "the model's output is not finite at the solution (it diverges from the data: check the initial values)";
    return;
  }
  const bool validated = std::isfinite(r.fit_validation) && r.n_validation > 0;
  const double fit = validated ? r.fit_validation : r.fit_estimation;
  const std::string on = validated ? "validation" : "estimation";
  char buf[160];
  if (!std::isfinite(fit)) {
    r.rejected = "the fit on the " + on + " data is undefined (the measured signal does not vary: no excitation)";
  } else if (fit < min_fit) {
    std::snprintf(buf, sizeof buf, "the fit on the %s data is %.4g %%, below the minimum of %.4g %% (--min-fit)",
                  on.c_str(), fit, min_fit);
    r.rejected = buf;
  }
}

}  // namespace pneuma::ident
