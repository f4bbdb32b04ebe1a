#include "kinematics/wrist_kinematics.hpp"

#include <cmath>

namespace pneuma::kinematics {

Eigen::Vector3d forward_position(const Eigen::Vector2d& theta, double lever_m) noexcept {
  const double cx = std::cos(theta[0]), sx = std::sin(theta[0]);
  const double cy = std::cos(theta[1]), sy = std::sin(theta[1]);
  return lever_m * Eigen::Vector3d(cx * sy, -sx, cx * cy);
}

Eigen::Vector2d inverse_position(const Eigen::Vector3d& x) noexcept {
  return Eigen::Vector2d(std::atan2(-x[1], std::hypot(x[0], x[2])), std::atan2(x[0], x[2]));
}

Eigen::Vector4d muscle_lengths(const Eigen::Vector2d& theta, const MuscleGeometry& g) noexcept {
  Eigen::Vector4d l;
  for (int i = 0; i < 4; ++i) {
    const double th = theta[i < 2 ? 0 : 1];
    const double rg = i < 2 ? g.r_x : g.r_y;  // radius of gyration, first term
    const double rc = g.paper ? g.r : rg;     // radius of the cross term
    const double s2 = std::sin(th / 2);
    const double sign = (i % 2 == 0) ? 1.0 : -1.0;
    l[i] = std::sqrt(4 * rg * rg * s2 * s2 + g.l0[i] * g.l0[i] + sign * 2 * rc * g.l0[i] * std::sin(th));
  }
  return l;
}

}  // namespace pneuma::kinematics
