#include "hammerstein_law.hpp"

#include <algorithm>
#include <cmath>

namespace pneuma::impedance {

Vector4 gamma_eq26(double k, double c, double m) {
  return Vector4(1.0 / (k + c + m), 1.0 / (k + c), 1.0 / c, 1.0 / k);
}

Vector4 adapt_eq20(const Vector4& alpha_prev, const Vector4& gamma, double fe, double dx,
                   double dx_prev, double k, double c, double m, double period_s) noexcept {
  const double s = m * m * (k + m) * (dx - dx_prev) / (2 * c * k * period_s) + m * m * dx / (2 * k);
  return alpha_prev - period_s * gamma.cwiseProduct(regressor(fe)) * s;
}

Vector4 adapt_normalised(const Vector4& alpha_prev, const Vector4& gamma, double fe, double bpx,
                         double period_s) noexcept {
  const Vector4 u = regressor(fe);
  return alpha_prev - period_s * gamma.cwiseProduct(u) * (bpx / (1.0 + u.squaredNorm()));
}

Vector4 project_eq21(const Vector4& a) noexcept {
  return Vector4(std::clamp(a[0], 0.0, 1.0), std::clamp(a[1], 0.0, 10.0), std::max(a[2], 0.0),
                 std::clamp(a[3], 0.0, 1.0));
}

Vector4 project_monotone(const Vector4& a, const WorkingBounds& b) noexcept {
  const double a4 = std::clamp(a[0], 0.0, 1.0);
  const double a2 = std::clamp(a[2], b.alpha2_min, b.alpha2_max);
  const double a3 = std::clamp(a[1], 0.0, std::min(10.0, std::sqrt(3.0 * a2 * a4)));
  return Vector4(a4, a3, a2, 0.0);
}

}  // namespace pneuma::impedance
