// The environment's force law (paper eq. 2 and eq. 27, DESIGN.md §4.9):
//   F = K(t) (K_lin Δx + K_cub Δx³) + C_e Δẋ + M_e Δẍ
// eq. 2 is the linear spring (K_cub = 0, K(t) = 1); eq. 27 the cubic one with the
// time-varying stiffness K_e(t) = 15 sin(πt/10) + 15 N/mm³ (K_cub = 15 N/mm³ and
// K(t) = 1 + sin(πt/10), clipped at a floor > 0: it reaches 0 at t = 15 s).
// Unilateral (§4.9): force only while penetrating (Δx > 0), never pulling (F ≥ 0).
// The plant (plugins/plant) evaluates it on the simulated contact; identification fits
// its parameters to logged force and motion with its regressor and local stiffness.
// SI: N/m, N/m³, N·s/m, kg; Δx in m.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace pneuma::model {

struct EnvironmentLaw {
  double k_linear = 0.0;  ///< K_e of eq. 2 [N/m]
  double k_cubic = 0.0;   ///< K_e of eq. 27 [N/m³]
  double damping = 0.0;   ///< C_e [N·s/m]
  double mass = 0.0;      ///< M_e [kg]

  /// The stiffness terms scaled by K(t) (eq. 27's time variation).
  EnvironmentLaw with_stiffness_factor(double factor) const noexcept {
    return {factor * k_linear, factor * k_cubic, damping, mass};
  }
  /// K_lin Δx + K_cub Δx³.
  double spring(double dx) const noexcept { return k_linear * dx + k_cubic * dx * dx * dx; }
  /// dF/dΔx = K_lin + 3 K_cub Δx² (the contact's local stiffness).
  double local_stiffness(double dx) const noexcept { return k_linear + 3.0 * k_cubic * dx * dx; }
  /// Bilateral force of eq. 2 / 27.
  double force(double dx, double rate, double accel) const noexcept {
    return spring(dx) + damping * rate + mass * accel;
  }
  /// Unilateral force: 0 unless Δx > 0, and never below 0.
  double contact_force(double dx, double rate, double accel) const noexcept {
    return dx > 0.0 ? std::max(0.0, force(dx, rate, accel)) : 0.0;
  }
  /// ∂F/∂[K_lin, K_cub, C_e, M_e] (F is linear in them).
  static std::array<double, 4> regressor(double dx, double rate, double accel) noexcept {
    return {dx, dx * dx * dx, rate, accel};
  }
};

/// K(t) = max(floor, 1 + a sin(ω t + φ)) (eq. 27 with a = 1, ω = π/10; a = 0: constant 1).
struct StiffnessModulation {
  double amplitude = 0.0, omega_rad_s = 0.0, phase_rad = 0.0;
  double floor = 0.02;
  double factor(double t_s) const noexcept {
    if (amplitude == 0.0) return 1.0;
    return std::max(floor, 1.0 + amplitude * std::sin(omega_rad_s * t_s + phase_rad));
  }
};

}  // namespace pneuma::model
