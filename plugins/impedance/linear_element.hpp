// The linear dynamic element of eq. (4)–(6) and (9)–(12): M Δẍ' + C Δẋ' + K Δx' = v,
// discretised exactly (zero-order hold on v) at the block's period T.
//
// State order (DESIGN.md §4.3): x_st = [M Δẋ', M Δx'] with
//   A = [[-C/M, -K/M], [1, 0]],  B = [1, 0]ᵀ,  C_out = [0, 1/M]   (eq. 11).
// Degenerate elements used by the conventional controller (eq. 6 with M_d = 0):
//   M = 0, C > 0:  C Δẋ' + K Δx' = v       state [0, Δx'], exact first-order step;
//   M = 0, C = 0:  Δx' = v / K              static, direct feedthrough.
// The sampled response equals the continuous one at t = kT for v held over each period
// (tests/control/test_linear_element.cpp checks it against the analytic solution).
// Units are whatever the caller uses consistently (the blocks pick m or mm).
#pragma once

#include <Eigen/Core>

namespace pneuma::impedance {

enum class ElementOrder { static_gain, first_order, second_order };

class LinearElement {
 public:
  /// M, C, K >= 0 and at least K > 0 or C > 0 (else there is no element to integrate).
  /// Throws std::invalid_argument with a message naming the offending parameter.
  LinearElement(double m, double c, double k, double period_s);
  LinearElement() = default;

  /// Δx'(k) = C_out x_st(k) + D v(k): D ≠ 0 only for the static element.
  double output(double v) const noexcept { return c_out_.dot(x_) + d_ * v; }
  /// Δẋ'(k) at input v(k): from the state (second order), (v − K Δx')/C (first order),
  /// 0 (static).
  double rate(double v) const noexcept;
  /// x_st(k+1) = Ad x_st(k) + Bd v(k).
  void advance(double v) noexcept { x_ = ad_ * x_ + bd_ * v; }
  void reset() noexcept { x_.setZero(); }

  const Eigen::Vector2d& state() const noexcept { return x_; }
  Eigen::Vector2d& state() noexcept { return x_; }
  const Eigen::Matrix2d& a() const noexcept { return a_; }
  const Eigen::Matrix2d& ad() const noexcept { return ad_; }
  const Eigen::Vector2d& bd() const noexcept { return bd_; }
  ElementOrder order() const noexcept { return order_; }
  double m() const noexcept { return m_; }
  double c() const noexcept { return c_; }
  double k() const noexcept { return k_; }

 private:
  ElementOrder order_ = ElementOrder::static_gain;
  double m_ = 0.0, c_ = 0.0, k_ = 1.0;
  Eigen::Matrix2d a_ = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d ad_ = Eigen::Matrix2d::Zero();
  Eigen::Vector2d bd_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d c_out_ = Eigen::Vector2d::Zero();
  double d_ = 1.0;
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
};

/// exp([[A, B], [0, 0]] T) → (Ad, Bd): the exact zero-order-hold discretisation.
void discretise_zoh(const Eigen::Matrix2d& a, const Eigen::Vector2d& b, double period_s,
                    Eigen::Matrix2d& ad, Eigen::Vector2d& bd);

}  // namespace pneuma::impedance
