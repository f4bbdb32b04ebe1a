// The Hammerstein impedance model (paper eq. 8–12, 26; DESIGN.md §4.3–4.4): a static map
// of the force error F_e in series with the linear element (linear_element.hpp),
//   V_e = Ũ α,  Ũ = [F_e³, F_e², F_e, 1],  α = [α4, α3, α2, α1]       (eq. 8, 12)
//   M' Δẍ' + C' Δẋ' + K' Δx' = V_e                                    (eq. 9–11)
// α in this order throughout (§4.4: α0 = [0, 0, 1, 0] is α2 = 1, the conventional model).
// The controller (plugins/impedance) steps it one tick at a time; identification fits it
// to a log with simulate() and its forward sensitivities. Both run the same arithmetic:
// LinearElement::output/advance on V_e = static_map(α, F_e).
// Δx'(k) is the element's output before V_e(k) is applied (D = 0): y(k) = C_out x(k).
// Lengths in one unit L (M' N·s²/L, C' N·s/L, K' N/L); forces in N.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "pneuma/model/linear_element.hpp"

namespace pneuma::model {

using Vector4 = Eigen::Matrix<double, 4, 1>;

/// Ũ = [F_e³, F_e², F_e, 1] (eq. 12).
inline Vector4 regressor(double fe) noexcept { return Vector4(fe * fe * fe, fe * fe, fe, 1.0); }

/// V_e = Ũ α (eq. 8), summed pairwise as (α4 F³ + α2 F) + (α3 F² + α1): the order of
/// Eigen's Vector4 dot that it replaces (the logs stay byte-identical), in registers
/// (a Vector4 built in memory and read back stalls the simulation's loop).
inline double static_map(const Vector4& alpha, double fe) noexcept {
  const double f2 = fe * fe;
  return (f2 * fe * alpha[0] + fe * alpha[2]) + (f2 * alpha[1] + alpha[3]);
}

/// Diagonal of Γ (eq. 26) for the element (M', C', K'):
/// diag(1/(K'+C'+M'), 1/(K'+C'), 1/C', 1/K') ↔ (γ1 … γ4) ↔ (α4 … α1).
inline Vector4 gamma_eq26(const ElementParams& p) noexcept {
  return Vector4(1.0 / (p.k + p.c + p.m), 1.0 / (p.k + p.c), 1.0 / p.c, 1.0 / p.k);
}

struct HammersteinParams {
  Vector4 alpha = Vector4(0.0, 0.0, 1.0, 0.0);  ///< [α4, α3, α2, α1]
  ElementParams element;                         ///< M', C', K' in the length unit
};

/// Number of parameters simulate() differentiates: [α4 α3 α2 α1 M' C' K' Δẋ'0 Δx'0].
inline constexpr int kSensitivities = 9;

/// n = u.size() samples of y(k) = Δx'(k) for V_e(k) = Ũ(u_k)·α held over each period,
/// from the physical initial state z0 = [Δẋ'(0), Δx'(0)] (x(0) = [M'Δẋ'0, M'Δx'0]);
/// `element` must be second order. With `ds` (element.sensitivity()) also
/// ∂y(k)/∂[α4 α3 α2 α1 M' C' K' Δẋ'0 Δx'0] into sens[9k …]. z_end (optional): the state
/// after the last sample as [Δẋ', Δx']; s_end (optional, needs ds): its 2×9 sensitivity,
/// row major.
void simulate(const LinearElement& element, const Vector4& alpha, std::span<const double> u,
              const Eigen::Vector2d& z0, double* y, const ElementSensitivity* ds = nullptr, double* sens = nullptr,
              double* z_end = nullptr, double* s_end = nullptr);

/// Δx'(k), k = 0 … n−1, for the input F_e(k) held over each period dt, from the state
/// [Δẋ'(0), Δx'(0)] = [z0_rate, z0]. Throws std::invalid_argument unless M' > 0.
std::vector<double> simulate_hammerstein(const HammersteinParams& h, std::span<const double> fe, double dt,
                                         double z0_rate = 0.0, double z0 = 0.0);

}  // namespace pneuma::model
