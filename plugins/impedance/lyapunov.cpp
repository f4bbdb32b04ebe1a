#include "impedance/lyapunov.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace pneuma::impedance {

Eigen::Matrix2d solve_lyapunov(const Eigen::Matrix2d& a, const Eigen::Matrix2d& q) {
  // Unknowns p = [P11, P12, P22]; rows are the (1,1), (1,2), (2,2) entries of P A + Aᵀ P.
  Eigen::Matrix3d m;
  m << 2 * a(0, 0), 2 * a(1, 0), 0.0,
       a(0, 1), a(0, 0) + a(1, 1), a(1, 0),
       0.0, 2 * a(0, 1), 2 * a(1, 1);
  const Eigen::Vector3d rhs(-q(0, 0), -q(0, 1), -q(1, 1));
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
  if (!lu.isInvertible()) throw std::invalid_argument("eq. (14) has no unique P: A is not Hurwitz");
  const Eigen::Vector3d p = lu.solve(rhs);
  Eigen::Matrix2d out;
  out << p[0], p[1], p[1], p[2];
  return out;
}

Eigen::Matrix2d p_closed_form(const model::ElementParams& e) {
  const double m = e.m, c = e.c, k = e.k;
  Eigen::Matrix2d p;
  const double p12 = m / (2 * k);
  p << m * (k + m) / (2 * c * k), p12, p12, (k * (m + k) + c * c) / (2 * c * k);
  return p;
}

Eigen::Matrix2d p_eq15_printed(const model::ElementParams& e) {
  const double m = e.m, c = e.c, k = e.k;
  Eigen::Matrix2d p = p_closed_form(e);
  p(1, 1) = (m + c + k) / (2 * c * k);
  return p;
}

}  // namespace pneuma::impedance
