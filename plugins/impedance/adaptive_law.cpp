#include "impedance/adaptive_law.hpp"

#include <algorithm>
#include <cmath>

namespace pneuma::impedance {

double dead_zone(double e, double width) noexcept {
  if (e > width) return e - width;
  if (e < -width) return e + width;
  return 0.0;
}

Vector4 working_step(const Vector4& alpha, const Vector4& alpha0, const WorkingLaw& law, const ErrorSplit& e,
                     double dz, bool touching, double period_s) noexcept {
  Vector4 g = -law.leak * (alpha - alpha0);
  if (touching) {
    const Vector4 u = model::regressor(e.total);
    const double w = e.total / law.band_n;
    Vector4 grad = u * (dead_zone(e.total, dz) / (1.0 + u.squaredNorm()));
    grad[3] /= 1.0 + w * w;  // integral separation on the bias only: it is what winds up
    // ringing (the error's fast part) means the gain is too high: back towards α0, no lower
    const double h = dead_zone(e.fast, dz);
    const double above = std::max(0.0, alpha[2] - alpha0[2]);
    grad[2] -= std::min(law.ringing * h * h / (1.0 + h * h), above / (period_s * law.rates[2] + 1e-300));
    g += grad;
  }
  return alpha + period_s * law.rates.cwiseProduct(g);
}

Vector4 project_working(const Vector4& a, const WorkingBounds& b) noexcept {
  const double s = b.alpha2_max, e = b.error_range;
  const double a2 = std::clamp(a[2], b.alpha2_min, s);
  const double room = std::max(0.0, s - a2);  // slope left for the cubic terms at |e| = E
  const double a4 = std::clamp(a[0], 0.0, std::min(b.alpha4_max, room / (3.0 * e * e)));
  const double m3 = std::min({b.alpha3_max, std::sqrt(3.0 * a2 * a4), (room - 3.0 * a4 * e * e) / (2.0 * e)});
  const double a3 = std::clamp(a[1], -std::max(0.0, m3), std::max(0.0, m3));
  return Vector4(a4, a3, a2, std::clamp(a[3], -b.alpha1_max, b.alpha1_max));
}

void ErrorSplit::update(double fe, double a) noexcept {
  total = fe;
  slow += a * (fe - slow);
  fast = fe - slow;
}

double NoiseLevel::update(double force) noexcept {
  if (s_[3] >= 2.0) {
    const double d = std::abs(force - 2.0 * s_[0] + s_[1]);
    s_[2] = std::max(kFloor, s_[2] * (d > s_[2] ? 1.0 + kRate : 1.0 - kRate));
  } else {
    s_[3] += 1.0;
  }
  s_[1] = s_[0];
  s_[0] = force;
  return sigma();
}

}  // namespace pneuma::impedance
