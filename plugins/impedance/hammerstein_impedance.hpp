// Hammerstein adaptive (HA) impedance controller (eq. 8–21): the static cubic
// V_e = Ũ α (eq. 8) feeds the linear element M'Δẍ' + C'Δẋ' + K'Δx' = V_e (eq. 9–12,
// exact discretisation), α adapts by eq. (17)/(20) with Γ of eq. (26), projected by
// eq. (21); x_r follows eq. (7) (reference_law.hpp). Per tick k:
//   Δx'(k) = C x_st(k);  α(k) = Proj(α(k−1) − T Γ Ũᵀ s(k));  V_e(k) = Ũ(k) α(k);
//   x_st(k+1) = Ad x_st(k) + Bd V_e(k).
//   mode paper:   s(k) from eq. (20) (backward difference of Δx'), projection eq. (21),
//                 model and adaptation run on every tick (contact only switches x_r);
//   mode working: s(k) = Bᵀ P x_st(k) / (1 + ‖Ũ‖²) with P from eq. (14), monotone
//                 projection with a floor on α2 (hammerstein_law.hpp); outside contact the
//                 element restarts from rest and α is frozen or reset to α0 (DESIGN §4.2, 4.5).
// K', C', M' > 0 in SI (N/m, N·s/m, N·s²/m); the law runs in settings.length_scale units,
// which is what gives the paper's "K' = C' = M' = 1" (mm and N, DESIGN §4.6) its meaning.
#pragma once

#include <Eigen/Core>

#include "conventional_impedance.hpp"
#include "hammerstein_law.hpp"
#include "linear_element.hpp"
#include "reference_law.hpp"

namespace pneuma::impedance {

enum class OutsideContact { freeze, reset };

struct HammersteinSettings {
  ImpedanceSettings base;
  Vector4 alpha0 = Vector4(0.0, 0.0, 1.0, 0.0);
  Vector4 gamma = Vector4::Zero();  ///< diag Γ (γ1 … γ4), internal units
  WorkingBounds bounds;
  OutsideContact outside = OutsideContact::freeze;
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
};

}  // namespace pneuma::impedance
