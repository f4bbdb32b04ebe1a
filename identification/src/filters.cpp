#include "pneuma/ident/filters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace pneuma::ident {

namespace {

std::vector<double> biquad(const std::vector<double>& x, const double b[3], const double a[3]) {
  std::vector<double> y(x.size());
  // Start at rest on the first sample (a unit-DC-gain filter then passes it unchanged).
  double x1 = x.front(), x2 = x.front(), y1 = x.front(), y2 = x.front();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double v = b[0] * x[i] + b[1] * x1 + b[2] * x2 - a[1] * y1 - a[2] * y2;
    x2 = x1;
    x1 = x[i];
    y2 = y1;
    y1 = v;
    y[i] = v;
  }
  return y;
}

}  // namespace

std::vector<double> lowpass_zero_phase(std::span<const double> x, double dt_s, double cutoff_hz) {
  if (x.size() < 3) return {x.begin(), x.end()};
  if (!(cutoff_hz > 0.0) || cutoff_hz >= 0.5 / dt_s) throw std::invalid_argument("low-pass cutoff must be in (0, Nyquist)");
  const double k = std::tan(M_PI * cutoff_hz * dt_s), q = std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + q * k + k * k);
  const double b[3] = {k * k * norm, 2.0 * k * k * norm, k * k * norm};
  const double a[3] = {1.0, 2.0 * (k * k - 1.0) * norm, (1.0 - q * k + k * k) * norm};
  const std::size_t n = x.size();
  const std::size_t pad = std::min<std::size_t>(n - 1, static_cast<std::size_t>(3.0 / (cutoff_hz * dt_s)) + 1);
  std::vector<double> ext;
  ext.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) ext.push_back(2.0 * x[0] - x[i]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) ext.push_back(2.0 * x[n - 1] - x[n - 1 - i]);
  std::vector<double> y = biquad(ext, b, a);
  std::reverse(y.begin(), y.end());
  y = biquad(y, b, a);
  std::reverse(y.begin(), y.end());
  return {y.begin() + static_cast<std::ptrdiff_t>(pad), y.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

std::vector<double> interpolate(std::span<const double> t, std::span<const double> y, std::span<const double> t_new) {
  std::vector<double> out(t_new.size());
  std::size_t j = 0;
  for (std::size_t k = 0; k < t_new.size(); ++k) {
    while (j + 2 < t.size() && t[j + 1] < t_new[k]) ++j;
    const double w = (t_new[k] - t[j]) / (t[j + 1] - t[j]);
    out[k] = y[j] + std::clamp(w, 0.0, 1.0) * (y[j + 1] - y[j]);
  }
  return out;
}

namespace {

/// Row `deriv` of the cubic least-squares projector for sample positions j − c … at offset `at`.
std::vector<double> savgol_at(int window, int deriv, int at) {
  const int c = window / 2;
  Eigen::MatrixXd v(window, 4);
  for (int j = 0; j < window; ++j) {
    const double s = static_cast<double>(j - c - at);
    v(j, 0) = 1.0;
    v(j, 1) = s;
    v(j, 2) = s * s;
    v(j, 3) = s * s * s;
  }
  const Eigen::MatrixXd proj = (v.transpose() * v).ldlt().solve(v.transpose());
  const double fact = deriv == 0 ? 1.0 : deriv == 1 ? 1.0 : deriv == 2 ? 2.0 : 6.0;
  std::vector<double> h(window);
  for (int j = 0; j < window; ++j) h[j] = fact * proj(deriv, j);
  return h;
}

}  // namespace

std::vector<double> savgol_coefficients(int window, int deriv) {
  if (window < 5 || window % 2 == 0) throw std::invalid_argument("Savitzky-Golay window must be odd and >= 5");
  if (deriv < 0 || deriv > 3) throw std::invalid_argument("Savitzky-Golay derivative order must be 0..3");
  return savgol_at(window, deriv, 0);
}

std::vector<double> savgol(std::span<const double> y, double dt_s, int window, int deriv) {
  const std::vector<double> h = savgol_coefficients(window, deriv);
  const int n = static_cast<int>(y.size()), c = window / 2;
  std::vector<double> out(y.size(), 0.0);
  if (n < window) throw std::invalid_argument("fewer samples than the Savitzky-Golay window");
  const double scale = 1.0 / std::pow(dt_s, deriv);
  for (int i = c; i < n - c; ++i) {
    double s = 0.0;
    for (int j = 0; j < window; ++j) s += h[j] * y[i - c + j];
    out[i] = s * scale;
  }
  for (int i = 0; i < c; ++i) {  // ends: the polynomial of the first/last full window
    const std::vector<double> hl = savgol_at(window, deriv, i - c), hr = savgol_at(window, deriv, c - i);
    double sl = 0.0, sr = 0.0;
    for (int j = 0; j < window; ++j) {
      sl += hl[j] * y[j];
      sr += hr[j] * y[n - window + j];
    }
    out[i] = sl * scale;
    out[n - 1 - i] = sr * scale;
  }
  return out;
}

}  // namespace pneuma::ident
