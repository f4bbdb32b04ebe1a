// Fit quality: fit % = 100 (1 − ‖y − ŷ‖ / ‖y − ȳ‖) (the NRMSE fit of system
// identification toolboxes), and the normalised residual autocorrelation with its 99 %
// band ±2.576/√N for a white residual.
#pragma once

#include <span>
#include <vector>

namespace pneuma::ident {

double fit_percent(std::span<const double> y, std::span<const double> yhat);
double rms(std::span<const double> x);

struct Whiteness {
  std::vector<double> acf;  ///< r(k)/r(0), k = 0 … max_lag
  double band = 0.0;        ///< 2.576/√N
  int outside = 0;          ///< lags 1 … max_lag with |r| > band
};
Whiteness residual_whiteness(std::span<const double> e, int max_lag);

}  // namespace pneuma::ident
