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
// The model (static map, element, Γ of eq. 26) is pneuma's domain model, the one that
// identification fits (pneuma/model/hammerstein.hpp). (M', C', K') > 0 arrive in SI
// (N·s²/m, N·s/m, N/m) and are converted once to settings.length_scale units, which is
// what gives the paper's "K' = C' = M' = 1" (mm and N, DESIGN §4.6) its meaning; Γ is
// built here from the converted element (gamma_rule eq26) or taken from gamma_values.
#pragma once

#include <Eigen/Core>

#include "impedance/adaptive_law.hpp"
#include "impedance/conventional_impedance.hpp"
#include "impedance/hammerstein_law.hpp"
#include "impedance/reference_law.hpp"
#include "pneuma/model/hammerstein.hpp"

namespace pneuma::impedance {

enum class OutsideContact { freeze, reset };
enum class GammaRule { eq26, values };

struct HammersteinSettings {
  ImpedanceSettings base;
  Vector4 alpha0 = Vector4(0.0, 0.0, 1.0, 0.0);
  GammaRule gamma_rule = GammaRule::eq26;    ///< mode paper: Γ of eq. 26, or gamma_values
  Vector4 gamma_values = Vector4::Ones();    ///< diag Γ (γ1 … γ4), internal units
  double gamma_scale = 1.0;                  ///< multiplies Γ (paper) and law.rates (working)
  WorkingLaw law;                            ///< mode working
  OutsideContact outside = OutsideContact::reset;
};

class HammersteinImpedance {
 public:
  HammersteinImpedance() = default;
  /// (M', C', K') in SI; throws std::invalid_argument unless all are > 0.
  HammersteinImpedance(const HammersteinSettings& s, const model::ElementParams& si, double period_s);

  StepResult step(double x_p, double x, double force, double force_ref, bool contact) noexcept;
  void reset() noexcept;

  const Vector4& alpha() const noexcept { return alpha_; }
  Vector4& alpha() noexcept { return alpha_; }
  const model::LinearElement& element() const noexcept { return element_; }
  model::LinearElement& element() noexcept { return element_; }
  /// diag Γ in use (mode paper): gamma_scale · (eq. 26 of the element | gamma_values).
  const Vector4& gamma() const noexcept { return gamma_; }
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

 private:
  HammersteinSettings s_;
  model::LinearElement element_;  ///< (M', C', K') in the internal length unit
  Vector4 gamma_ = Vector4::Zero();
  Eigen::Matrix2d p_ = Eigen::Matrix2d::Identity();
  double period_s_ = 1e-3;
  Vector4 alpha_ = Vector4(0.0, 0.0, 1.0, 0.0);
  double dx_prev_ = 0.0;  ///< Δx'(k−1), internal length unit
  NoiseLevel noise_;
  ErrorSplit split_;
  double split_a_ = 0.05;
  double in_contact_ = 0.0;
};

}  // namespace pneuma::impedance
