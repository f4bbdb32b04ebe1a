// Exact zero-order-hold discretisation of M z̈ + C ż + K z = v with state [ż, z] and its
// derivatives with respect to (M, C, K) (Van Loan: d exp(F)[E] is the upper-right block of
// exp([[F, E], [0, F]])), and one segment's simulation with forward sensitivities.
#pragma once

#include <Eigen/Core>

namespace pneuma::ident::detail {

struct Zoh {
  Eigen::Matrix2d ad;
  Eigen::Vector2d bd;
  Eigen::Matrix2d dad[3];  ///< ∂/∂M, ∂/∂C, ∂/∂K
  Eigen::Vector2d dbd[3];
};

Zoh discretise(double m, double c, double k, double dt, bool derivatives);

/// Simulates n samples of y(k) = z(k) from z(0) = z0 with v(k) = Ũ(u_k)·α; y[k] output.
/// With sens != nullptr also ∂y(k)/∂[α4 α3 α2 α1 M C K ż0 z0] into sens[k*9 …], and the
/// final state and its sensitivity (2×9, row major) into z_end / s_end.
void simulate_segment(const Zoh& d, const double* alpha, const double* u, int n, const double* z0, double* y,
                      double* sens, double* z_end, double* s_end);

}  // namespace pneuma::ident::detail
