// The Hammerstein impedance model's static element and adaptive law (eq. 8–21, 26).
//
// Static element (eq. 8, 12): V_e = Ũ α, Ũ = [F_e³, F_e², F_e, 1], α = [α4, α3, α2, α1]
// (DESIGN.md §4.4: this order throughout, so α0 = [0, 0, 1, 0] is α2 = 1).
// Γ of eq. (26): diag(1/(K'+C'+M'), 1/(K'+C'), 1/C', 1/K') ↔ (γ1 … γ4) ↔ (α4 … α1).
//
// Adaptive law, continuous (eq. 17): α̇ = −Γ Ũᵀ Bᵀ P x_st, Bᵀ P x_st = P11 x1 + P12 x2.
//   paper   (eq. 20 exactly): α(k) = α(k−1) − T Γ Ũᵀ s,
//           s = M'²(K'+M')/(2C'K') · (Δx'(k) − Δx'(k−1))/T + M'²/(2K') · Δx'(k)
//           (eq. 17 with x_st = [M'Δẋ', M'Δx'] and Δẋ' by a backward difference);
//   working: adaptive_law.hpp (the force-error law that replaces it, issue 13).
// Projection (eq. 21, closed bounds, §4.5): α1 ∈ [0, 1], α2 ≥ 0, α3 ∈ [0, 10], α4 ∈ [0, 1].
// All lengths in the caller's unit (the block's length_unit), forces in N.
#pragma once

#include <Eigen/Core>

namespace pneuma::impedance {

using Vector4 = Eigen::Matrix<double, 4, 1>;

/// Ũ = [F_e³, F_e², F_e, 1] (eq. 12).
inline Vector4 regressor(double fe) noexcept { return Vector4(fe * fe * fe, fe * fe, fe, 1.0); }

/// V_e = Ũ α (eq. 8).
inline double static_map(const Vector4& alpha, double fe) noexcept { return regressor(fe).dot(alpha); }

/// Diagonal of Γ from eq. (26).
Vector4 gamma_eq26(double k, double c, double m);

/// One step of eq. (20) as printed: returns α(k) before projection.
Vector4 adapt_eq20(const Vector4& alpha_prev, const Vector4& gamma, double fe, double dx,
                   double dx_prev, double k, double c, double m, double period_s) noexcept;

/// Eq. (21) with closed bounds.
Vector4 project_eq21(const Vector4& alpha) noexcept;

}  // namespace pneuma::impedance
