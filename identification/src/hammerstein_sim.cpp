#include "hammerstein_sim.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include "pneuma/ident/hammerstein_fit.hpp"

namespace pneuma::ident::detail {

Zoh discretise(double m, double c, double k, double dt, bool derivatives) {
  Eigen::Matrix3d f = Eigen::Matrix3d::Zero();
  f(0, 0) = -c / m * dt;
  f(0, 1) = -k / m * dt;
  f(1, 0) = dt;
  f(0, 2) = dt / m;
  Zoh z;
  const Eigen::Matrix3d e = f.exp();
  z.ad = e.topLeftCorner<2, 2>();
  z.bd = e.topRightCorner<2, 1>();
  if (!derivatives) return z;
  Eigen::Matrix3d df[3];
  for (auto& x : df) x.setZero();
  df[0](0, 0) = c / (m * m) * dt;  // ∂/∂M
  df[0](0, 1) = k / (m * m) * dt;
  df[0](0, 2) = -dt / (m * m);
  df[1](0, 0) = -dt / m;  // ∂/∂C
  df[2](0, 1) = -dt / m;  // ∂/∂K
  for (int j = 0; j < 3; ++j) {
    Eigen::Matrix<double, 6, 6> big = Eigen::Matrix<double, 6, 6>::Zero();
    big.topLeftCorner<3, 3>() = f;
    big.bottomRightCorner<3, 3>() = f;
    big.topRightCorner<3, 3>() = df[j];
    const Eigen::Matrix<double, 6, 6> eb = big.exp();
    const Eigen::Matrix3d de = eb.topRightCorner<3, 3>();
    z.dad[j] = de.topLeftCorner<2, 2>();
    z.dbd[j] = de.topRightCorner<2, 1>();
  }
  return z;
}

void simulate_segment(const Zoh& d, const double* alpha, const double* u, int n, const double* z0, double* y,
                      double* sens, double* z_end, double* s_end) {
  double z[2] = {z0[0], z0[1]};
  // s: 2 × 9, columns α4 α3 α2 α1 M C K ż0 z0.
  double s[2][9] = {{0, 0, 0, 0, 0, 0, 0, 1, 0}, {0, 0, 0, 0, 0, 0, 0, 0, 1}};
  const double a00 = d.ad(0, 0), a01 = d.ad(0, 1), a10 = d.ad(1, 0), a11 = d.ad(1, 1);
  const double b0 = d.bd[0], b1 = d.bd[1];
  for (int k = 0; k < n; ++k) {
    y[k] = z[1];
    const double f = u[k], f2 = f * f;
    const double reg[4] = {f2 * f, f2, f, 1.0};
    const double v = alpha[0] * reg[0] + alpha[1] * reg[1] + alpha[2] * reg[2] + alpha[3];
    if (sens) {
      for (int j = 0; j < 9; ++j) sens[k * 9 + j] = s[1][j];
      double ns[2][9];
      for (int j = 0; j < 9; ++j) {
        ns[0][j] = a00 * s[0][j] + a01 * s[1][j];
        ns[1][j] = a10 * s[0][j] + a11 * s[1][j];
      }
      for (int j = 0; j < 4; ++j) {
        ns[0][j] += b0 * reg[j];
        ns[1][j] += b1 * reg[j];
      }
      for (int j = 0; j < 3; ++j) {
        ns[0][4 + j] += d.dad[j](0, 0) * z[0] + d.dad[j](0, 1) * z[1] + d.dbd[j][0] * v;
        ns[1][4 + j] += d.dad[j](1, 0) * z[0] + d.dad[j](1, 1) * z[1] + d.dbd[j][1] * v;
      }
      for (int j = 0; j < 9; ++j) {
        s[0][j] = ns[0][j];
        s[1][j] = ns[1][j];
      }
    }
    const double z0n = a00 * z[0] + a01 * z[1] + b0 * v, z1n = a10 * z[0] + a11 * z[1] + b1 * v;
    z[0] = z0n;
    z[1] = z1n;
  }
  if (z_end) {
    z_end[0] = z[0];
    z_end[1] = z[1];
  }
  if (s_end)
    for (int j = 0; j < 9; ++j) {
      s_end[j] = s[0][j];
      s_end[9 + j] = s[1][j];
    }
}

}  // namespace pneuma::ident::detail

namespace pneuma::ident {

std::vector<double> simulate_hammerstein(const HammersteinModel& h, std::span<const double> fe, double dt,
                                         double z0_rate, double z0) {
  const detail::Zoh d = detail::discretise(h.m, h.c, h.k, dt, false);
  std::vector<double> y(fe.size());
  const double z[2] = {z0_rate, z0};
  detail::simulate_segment(d, h.alpha, fe.data(), static_cast<int>(fe.size()), z, y.data(), nullptr, nullptr, nullptr);
  return y;
}

}  // namespace pneuma::ident
