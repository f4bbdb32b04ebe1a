// Hammerstein adaptive (HA) impedance controller (eq. 8–21): the static cubic
// V_e = Ũ α (eq. 8) feeds the linear element M'Δẍ' + C'Δẋ' + K'Δx' = V_e (eq. 9–12,
// exact discretisation); x_r follows eq. (7) (reference_law.hpp). Per tick k:
//   mode paper:   Δx'(k) = C x_st(k); α(k) = Proj_21(α(k−1) − T Γ Ũᵀ s(k)) with s(k) of
//                 eq. (20) and Γ of eq. (26); V_e(k) = Ũ(k) α(k); x_st(k+1) = Ad x_st + Bd V_e;
//                 model and adaptation run on every tick (contact only switches x_r);
//   mode working: α(k) by adaptive_law.hpp (the force error's gradient with its robust
//                 modifications, projected onto a monotone map of bounded gain);
//                 V_e(k) = Ũ(k) α(k); x_st(k+1) = Ad x_st(k) + Bd V_e(k); Δx'(k) = C x_st(k+1),
//                 the element's output at the end of the hold interval (with the paper's
//                 D = 0 read at its start, a fast element answers one tick late, and that
//                 tick costs 16 % of impact on eq. 27's contact with the second-order servo). Outside contact the element
//                 restarts from rest, α1 returns to α0's (it holds the surface's motion of
//                 that contact), α2…α4 are frozen or reset (`outside`).
// K', C', M' > 0 in SI (N/m, N·s/m, N·s²/m); the law runs in settings.length_scale units,
// which is what gives the paper's "K' = C' = M' = 1" (mm and N, DESIGN §4.6) its meaning.
#pragma once

#include <Eigen/Core>

#include "impedance/adaptive_law.hpp"
#include "impedance/conventional_impedance.hpp"
#include "impedance/hammerstein_law.hpp"
#include "impedance/linear_element.hpp"
#include "impedance/reference_law.hpp"

namespace pneuma::impedance {

enum class OutsideContact { freeze, reset };

struct HammersteinSettings {
  ImpedanceSettings base;
  Vector4 alpha0 = Vector4(0.0, 0.0, 1.0, 0.0);
  Vector4 gamma = Vector4::Zero();  ///< diag Γ (γ1 … γ4), internal units (mode paper)
  WorkingLaw law;                   ///< mode working
  OutsideContact outside = OutsideContact::reset;
};

class HammersteinImpedance {
 public:
  HammersteinImpedance() = default;
  /// k, c, m in SI; throws std::invalid_argument unless all are > 0.
  HammersteinImpedance(const HammersteinSettings& s, double m, double c, double k, double period_s);

  StepResult step(double x_p, double x, double force, double force_ref, bool contact) noexcept;
  void reset() noexcept;

  const Vector4& alpha() const noexcept { return alpha_; }
  Vector4& alpha() noexcept { return alpha_; }
  const LinearElement& element() const noexcept { return element_; }
  LinearElement& element() noexcept { return element_; }
  const Eigen::Matrix2d& p() const noexcept { return p_; }
  double dx_prev() const noexcept { return dx_prev_; }
  NoiseLevel& noise() noexcept { return noise_; }
  ErrorSplit& split() noexcept { return split_; }
  /// 1 while the working law is in a contact (α1 restarts when a contact begins).
  double& in_contact() noexcept { return in_contact_; }
  /// At rest at Δx' = dx_m (m): x_st = [0, M'Δx'] (a swap from another controller).
  void start_from(double dx_m) noexcept;
  double& dx_prev() noexcept { return dx_prev_; }
  const HammersteinSettings& settings() const noexcept { return s_; }

  /// Γ of eq. (26) for SI k, c, m expressed in the internal unit `length_scale`.
  static Vector4 gamma_for(double m, double c, double k, double length_scale);

 private:
  HammersteinSettings s_;
  LinearElement element_;
  Eigen::Matrix2d p_ = Eigen::Matrix2d::Identity();
  double k_ = 1.0, c_ = 1.0, m_ = 1.0;  ///< internal units
  double period_s_ = 1e-3;
  Vector4 alpha_ = Vector4(0.0, 0.0, 1.0, 0.0);
  double dx_prev_ = 0.0;  ///< Δx'(k−1), internal length unit
  NoiseLevel noise_;
  ErrorSplit split_;
  double split_a_ = 0.05;
  double in_contact_ = 0.0;
};

}  // namespace pneuma::impedance
