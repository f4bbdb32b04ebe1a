// The linear dynamic element of the impedance models (paper eq. 4–6 and 9–12):
//   M z̈ + C ż + K z = v
// discretised exactly (zero-order hold on v) at a period T. z is Δx' (the position
// correction), v the force error (eq. 4–6) or the static map's V_e (eq. 8).
//
// Argument order, everywhere in pneuma: (M, C, K), as the equation reads; pass an
// ElementParams where three bare numbers could be swapped.
//
// State (DESIGN.md §4.3): x = [M ż, M z] with
//   A = [[−C/M, −K/M], [1, 0]],  B = [1, 0]ᵀ,  C_out = [0, 1/M],  D = 0   (eq. 10–11),
// so Ad = e^{AT}, Bd = ∫₀ᵀ e^{As} ds B (the upper blocks of exp([[A, B], [0, 0]] T)).
// Degenerate elements the conventional controller uses (eq. 6 with M_d = 0):
//   M = 0, C > 0:  C ż + K z = v     state [0, z], exact first-order step;
//   M = 0, C = 0:  z = v / K         static, direct feedthrough (D = 1/K).
// Identification fits (M, C, K) by the simulation error: sensitivity() gives ∂Ad, ∂Bd
// with respect to (M, C, K) by Van Loan's block exponential (d exp(F)[E] is the
// upper-right block of exp([[F, E], [0, F]])). Units are whatever the caller uses
// consistently: ElementParams::in_length_unit converts SI once (the paper's mm, N).
#pragma once

#include <Eigen/Core>

namespace pneuma::model {

/// M [N·s²/L], C [N·s/L], K [N/L] for a length unit L (SI: L = m).
struct ElementParams {
  double m = 1.0, c = 1.0, k = 1.0;
  /// The same element with lengths in a unit of which one metre holds `per_metre`
  /// (1000: mm, so 10 N/mm = 1e4 N/m becomes K = 10).
  ElementParams in_length_unit(double per_metre) const noexcept {
    return {m / per_metre, c / per_metre, k / per_metre};
  }
};

enum class ElementOrder { static_gain, first_order, second_order };

/// ∂Ad/∂θ, ∂Bd/∂θ for θ = (M, C, K) (second-order element, state [M ż, M z]).
struct ElementSensitivity {
  Eigen::Matrix2d dad[3];
  Eigen::Vector2d dbd[3];
};

class LinearElement {
 public:
  /// M, C, K >= 0 and at least K > 0 or C > 0 (else there is no element to integrate).
  /// Throws std::invalid_argument with a message naming the offending parameter.
  LinearElement(const ElementParams& p, double period_s);
  LinearElement() = default;

  /// z(k) = C_out x(k) + D v(k): D ≠ 0 only for the static element.
  double output(double v) const noexcept { return output(x_, v); }
  double output(const Eigen::Vector2d& x, double v) const noexcept {
    return (c_out_[0] * x[0] + c_out_[1] * x[1]) + d_ * v;
  }
  /// ż(k) at input v(k): from the state (second order), (v − K z)/C (first order), 0 (static).
  double rate(double v) const noexcept;
  /// x(k+1) = Ad x(k) + Bd v(k).
  void advance(double v) noexcept { x_ = next(x_, v); }
  /// Written out (Eigen's order of operations) so that a caller's local state stays in
  /// registers: Eigen's 2×2 product spills it on every step.
  Eigen::Vector2d next(const Eigen::Vector2d& x, double v) const noexcept {
    return {(ad_(0, 0) * x[0] + ad_(0, 1) * x[1]) + bd_[0] * v, (ad_(1, 0) * x[0] + ad_(1, 1) * x[1]) + bd_[1] * v};
  }
  void reset() noexcept { x_.setZero(); }
  /// At rest at z = z0 (ż = 0), in this element's state convention.
  void rest_at(double z0) noexcept;
  /// The state [M ż, M z] (second order) of the physical [ż, z].
  Eigen::Vector2d state_of(double rate, double z) const noexcept { return {p_.m * rate, p_.m * z}; }

  const Eigen::Vector2d& state() const noexcept { return x_; }
  Eigen::Vector2d& state() noexcept { return x_; }
  const Eigen::Matrix2d& a() const noexcept { return a_; }
  const Eigen::Matrix2d& ad() const noexcept { return ad_; }
  const Eigen::Vector2d& bd() const noexcept { return bd_; }
  ElementOrder order() const noexcept { return order_; }
  const ElementParams& params() const noexcept { return p_; }
  double period_s() const noexcept { return period_s_; }
  /// Van Loan sensitivities of (Ad, Bd); second-order elements only.
  ElementSensitivity sensitivity() const;

 private:
  ElementOrder order_ = ElementOrder::static_gain;
  ElementParams p_{0.0, 0.0, 1.0};
  double period_s_ = 1e-3;
  Eigen::Matrix2d a_ = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d ad_ = Eigen::Matrix2d::Zero();
  Eigen::Vector2d bd_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d c_out_ = Eigen::Vector2d::Zero();
  double d_ = 1.0;
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
};

/// exp([[A, B], [0, 0]] T) → (Ad, Bd): the exact zero-order-hold discretisation.
void discretise_zoh(const Eigen::Matrix2d& a, const Eigen::Vector2d& b, double period_s, Eigen::Matrix2d& ad,
                    Eigen::Vector2d& bd);

}  // namespace pneuma::model
