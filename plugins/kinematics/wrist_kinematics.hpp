// Kinematics of the 2-DOF bionic wrist (paper Fig. 2, eq. 22; DESIGN.md §4.10, §4.11).
//
// Forward: the end effector sits on a lever of length R (100 mm) at (0, 0, R) for θ = 0;
// the wrist turns by θ_X about X, then by θ_Y about the fixed Y axis:
//   x_ee = R_y(θ_Y) R_x(θ_X) [0, 0, R]ᵀ = R [cos θ_X sin θ_Y, −sin θ_X, cos θ_X cos θ_Y]
// (θ_X = 0: x = R sin θ_Y, z = R cos θ_Y). Arc length along each axis: s = R θ.
// Inverse: θ_Y = atan2(x, z), θ_X = atan2(−y, √(x² + z²)) (|θ| < π/2); from arc length,
// θ = s / R.
// Muscle lengths (eq. 22, with −4 r L0 sin(θ/2) cos(π − θ/2) = +2 r L0 sin θ):
//   L1,2 = √(4 r_x² sin²(θ_X/2) + L01,2² ± 2 r L01,2 sin θ_X)   (+ for 1, − for 2)
//   L3,4 = √(4 r_y² sin²(θ_Y/2) + L03,4² ± 2 r L03,4 sin θ_Y)
//   working: r = r_x for muscles 1–2, r = r_y for 3–4 (§4.11);
//   paper:   one r in the cross terms, as printed.
// SI throughout: m, rad.
#pragma once

#include <Eigen/Core>

namespace pneuma::kinematics {

struct MuscleGeometry {
  double r_x = 0.02;  ///< m, radius of gyration about X (muscles 1–2)
  double r_y = 0.02;  ///< m, about Y (muscles 3–4)
  Eigen::Vector4d l0 = Eigen::Vector4d::Constant(0.2);  ///< m, initial lengths L01 … L04
  bool paper = false;  ///< use `r` in the cross terms of eq. (22)
  double r = 0.02;     ///< m, the printed r (paper only)
};

Eigen::Vector3d forward_position(const Eigen::Vector2d& theta, double lever_m) noexcept;
inline Eigen::Vector2d arc_length(const Eigen::Vector2d& theta, double lever_m) noexcept {
  return theta * lever_m;
}
/// Angles of the direction of `x` (its length need not be R).
Eigen::Vector2d inverse_position(const Eigen::Vector3d& x) noexcept;
inline Eigen::Vector2d inverse_arc(const Eigen::Vector2d& s, double lever_m) noexcept {
  return s / lever_m;
}
/// Eq. (22).
Eigen::Vector4d muscle_lengths(const Eigen::Vector2d& theta, const MuscleGeometry& g) noexcept;

}  // namespace pneuma::kinematics
