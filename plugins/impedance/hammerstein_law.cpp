#include "impedance/hammerstein_law.hpp"

#include <algorithm>
#include <cmath>

namespace pneuma::impedance {

Vector4 adapt_eq20(const Vector4& alpha_prev, const Vector4& gamma, double fe, double dx, double dx_prev,
                   const model::ElementParams& e, double period_s) noexcept {
  const double m = e.m, c = e.c, k = e.k;
  const double s = m * m * (k + m) * (dx - dx_prev) / (2 * c * k * period_s) + m * m * dx / (2 * k);
  return alpha_prev - period_s * gamma.cwiseProduct(model::regressor(fe)) * s;
}

Vector4 project_eq21(const Vector4& a) noexcept {
  return Vector4(std::clamp(a[0], 0.0, 1.0), std::clamp(a[1], 0.0, 10.0), std::max(a[2], 0.0),
                 std::clamp(a[3], 0.0, 1.0));
}

}  // namespace pneuma::impedance
