#include "pneuma/model/hammerstein.hpp"

#include <stdexcept>

namespace pneuma::model {

void simulate(const LinearElement& element, const Vector4& alpha, std::span<const double> u,
              const Eigen::Vector2d& z0, double* y, const ElementSensitivity* ds, double* sens, double* z_end,
              double* s_end) {
  if (element.order() != ElementOrder::second_order)
    throw std::invalid_argument("the Hammerstein model needs M' > 0 (a second-order element)");
  // The state in a local (not the element's member): it stays in registers along the
  // chain x(k) → x(k+1); output() and next() are the arithmetic advance() runs.
  const LinearElement& e = element;
  const double m = e.params().m;
  Eigen::Vector2d x = e.state_of(z0[0], z0[1]);
  // S = ∂x/∂θ (2 × 9), columns α4 α3 α2 α1 M' C' K' Δẋ'0 Δx'0; x(0) = M' z0.
  using Sens = Eigen::Matrix<double, 2, kSensitivities>;
  Sens s = Sens::Zero();
  if (ds) {
    s.col(4) = z0;
    s(0, 7) = m;
    s(1, 8) = m;
  }
  const int n = static_cast<int>(u.size());
  for (int k = 0; k < n; ++k) {
    y[k] = e.output(x, 0.0);
    const double v = static_map(alpha, u[k]);
    if (ds) {
      const Vector4 reg = regressor(u[k]);
      // y = x2 / M': ∂y/∂θ = S₂θ / M', and −x2/M'² more for θ = M'.
      for (int j = 0; j < kSensitivities; ++j) sens[k * kSensitivities + j] = s(1, j) / m;
      sens[k * kSensitivities + 4] -= x[1] / (m * m);
      Sens ns = e.ad() * s;
      ns.leftCols<4>() += e.bd() * reg.transpose();
      for (int j = 0; j < 3; ++j) ns.col(4 + j) += ds->dad[j] * x + ds->dbd[j] * v;
      s = ns;
    }
    x = e.next(x, v);
  }
  if (z_end) {
    z_end[0] = x[0] / m;
    z_end[1] = x[1] / m;
  }
  if (s_end && ds)
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < kSensitivities; ++j)
        s_end[i * kSensitivities + j] = s(i, j) / m - (j == 4 ? x[i] / (m * m) : 0.0);
}

std::vector<double> simulate_hammerstein(const HammersteinParams& h, std::span<const double> fe, double dt,
                                         double z0_rate, double z0) {
  std::vector<double> y(fe.size());
  simulate(LinearElement(h.element, dt), h.alpha, fe, Eigen::Vector2d(z0_rate, z0), y.data());
  return y;
}

}  // namespace pneuma::model
