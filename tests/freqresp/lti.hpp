// Test support: continuous state-space models, their exact zero-order-hold discretisation,
// simulation from rest, and the exact responses the estimates are compared with.
#pragma once

#include <complex>
#include <cstdio>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "pneuma/analysis/freqresp/frequency_response.hpp"

namespace freqresp_test {

template <int N>
struct StateSpace {
  Eigen::Matrix<double, N, N> a;
  Eigen::Matrix<double, N, 1> b;
  Eigen::Matrix<double, 1, N> c;
  double d = 0.0;
};

/// Exact ZOH equivalent: exp([[A, B], [0, 0]] T) = [[A_d, B_d], [0, 1]] (Van Loan, IEEE TAC 1978).
template <int N>
StateSpace<N> zoh(const StateSpace<N>& sys, double t_s) {
  Eigen::Matrix<double, N + 1, N + 1> m = Eigen::Matrix<double, N + 1, N + 1>::Zero();
  m.template topLeftCorner<N, N>() = sys.a * t_s;
  m.template topRightCorner<N, 1>() = sys.b * t_s;
  const Eigen::Matrix<double, N + 1, N + 1> e = m.exp();
  return {e.template topLeftCorner<N, N>(), e.template topRightCorner<N, 1>(), sys.c, sys.d};
}

/// y[n] = C x[n] + D u[n], x[n+1] = A x[n] + B u[n], x[0] = 0.
template <int N>
std::vector<double> simulate(const StateSpace<N>& dsys, std::span<const double> u) {
  Eigen::Matrix<double, N, 1> x = Eigen::Matrix<double, N, 1>::Zero();
  std::vector<double> y(u.size());
  for (std::size_t n = 0; n < u.size(); ++n) {
    y[n] = (dsys.c * x)(0) + dsys.d * u[n];
    x = dsys.a * x + dsys.b * u[n];
  }
  return y;
}

/// H(z) = C (zI − A)^{-1} B + D at z = e^{j2πfT}: the exact response of the sampled system.
template <int N>
std::complex<double> discrete_response(const StateSpace<N>& dsys, double f_hz, double t_s) {
  using Mat = Eigen::Matrix<std::complex<double>, N, N>;
  const std::complex<double> z = std::polar(1.0, 2.0 * std::numbers::pi * f_hz * t_s);
  const Mat m = z * Mat::Identity() - dsys.a.template cast<std::complex<double>>();
  const Eigen::Matrix<std::complex<double>, N, 1> x = m.partialPivLu().solve(dsys.b.template cast<std::complex<double>>());
  return (dsys.c.template cast<std::complex<double>>() * x)(0) + dsys.d;
}

/// H(s) = C (sI − A)^{-1} B + D at s = j2πf: the continuous model, without the ZOH.
template <int N>
std::complex<double> continuous_response(const StateSpace<N>& sys, double f_hz) {
  using Mat = Eigen::Matrix<std::complex<double>, N, N>;
  const std::complex<double> s(0.0, 2.0 * std::numbers::pi * f_hz);
  const Mat m = s * Mat::Identity() - sys.a.template cast<std::complex<double>>();
  const Eigen::Matrix<std::complex<double>, N, 1> x = m.partialPivLu().solve(sys.b.template cast<std::complex<double>>());
  return (sys.c.template cast<std::complex<double>>() * x)(0) + sys.d;
}

/// 1/(τs + 1).
inline StateSpace<1> first_order_lag(double tau_s) {
  StateSpace<1> s;
  s.a << -1.0 / tau_s;
  s.b << 1.0 / tau_s;
  s.c << 1.0;
  return s;
}

/// ω_n²/(s² + 2ζω_n s + ω_n²), states (y, ẏ).
inline StateSpace<2> second_order(double zeta, double omega_n_rad_s) {
  StateSpace<2> s;
  s.a << 0.0, 1.0, -omega_n_rad_s * omega_n_rad_s, -2.0 * zeta * omega_n_rad_s;
  s.b << 0.0, omega_n_rad_s * omega_n_rad_s;
  s.c << 1.0, 0.0;
  return s;
}

/// y[n] = u[n − samples], zero before.
inline std::vector<double> delayed(std::span<const double> u, std::size_t samples) {
  std::vector<double> y(u.size(), 0.0);
  for (std::size_t n = samples; n < u.size(); ++n) y[n] = u[n - samples];
  return y;
}

struct Errors {
  double gain_pct = 0.0;   ///< worst |(|Ĥ| − |H|)/|H|| in %
  double phase_deg = 0.0;  ///< worst |arg(Ĥ/H)| in degrees (wrap-free)
  std::size_t points = 0;  ///< points compared (coherence above the threshold)
};

/// Worst gain and phase errors of `estimate` against `exact(f_hz)` over the points whose
/// coherence exceeds coherence_min; printed with `label` so the test log records them.
template <class Exact>
Errors compare(const pneuma::analysis::FrequencyResponse& estimate, Exact&& exact, double coherence_min,
               const std::string& label) {
  Errors e;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    if (estimate.coherence_at(i) <= coherence_min) continue;
    const std::complex<double> h = exact(estimate.f_hz[i]);
    const double gain = 100.0 * std::abs(std::abs(estimate.h[i]) / std::abs(h) - 1.0);
    const double phase = std::abs(std::arg(estimate.h[i] / h)) * 180.0 / std::numbers::pi;
    e.gain_pct = std::max(e.gain_pct, gain);
    e.phase_deg = std::max(e.phase_deg, phase);
    ++e.points;
  }
  std::printf("[errors] %-44s worst gain %.3g %%, worst phase %.3g deg over %zu points (coherence > %.2f)\n",
              label.c_str(), e.gain_pct, e.phase_deg, e.points, coherence_min);
  return e;
}

}  // namespace freqresp_test

namespace freqresp_test {

struct UncertaintyCheck {
  Errors confident;                 ///< errors over the points where 3σ̂_H < 1 % of |H|
  std::size_t outside_4_sigma = 0;  ///< points with |Ĥ − H| > 4σ̂_H
  std::size_t points = 0;
};

/// For noisy estimates: coherence > 0.99 bounds one period's (segment's) SNR, not the error of
/// the average, so the error is judged against the estimate's own σ̂_H = √variance instead.
template <class Exact>
UncertaintyCheck compare_with_uncertainty(const pneuma::analysis::FrequencyResponse& estimate, Exact&& exact,
                                          const std::string& label) {
  UncertaintyCheck c;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const std::complex<double> h = exact(estimate.f_hz[i]);
    const double sd = std::sqrt(estimate.variance[i]);
    ++c.points;
    if (std::abs(estimate.h[i] - h) > 4.0 * sd) ++c.outside_4_sigma;
    if (3.0 * sd >= 0.01 * std::abs(h)) continue;
    const double gain = 100.0 * std::abs(std::abs(estimate.h[i]) / std::abs(h) - 1.0);
    const double phase = std::abs(std::arg(estimate.h[i] / h)) * 180.0 / std::numbers::pi;
    c.confident.gain_pct = std::max(c.confident.gain_pct, gain);
    c.confident.phase_deg = std::max(c.confident.phase_deg, phase);
    ++c.confident.points;
  }
  std::printf("[errors] %-44s worst gain %.3g %%, worst phase %.3g deg over %zu points with 3σ̂ < 1 %%; "
              "%zu of %zu points beyond 4σ̂\n",
              label.c_str(), c.confident.gain_pct, c.confident.phase_deg, c.confident.points, c.outside_4_sigma, c.points);
  return c;
}

}  // namespace freqresp_test
