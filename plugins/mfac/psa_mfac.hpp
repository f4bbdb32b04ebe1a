// Compact-form model-free adaptive control with parameter self-adjustment (PSA-MFAC,
// eq. 23–25), one SISO loop. Per tick k, with er(k) = y_r(k) − y(k):
//   φ̂(k) = φ̂(k−1) + η Δu(k−1) / (μ + Δu(k−1)²) · (Δy(k) − φ̂(k−1) Δu(k−1))     (eq. 23)
//   reset: φ̂(k) = φ̂(1) if |φ̂(k)| ≤ ε, |Δu(k−1)| ≤ ε or sign φ̂(k) ≠ sign φ̂(1)  (Hou)
//   u(k) = u(k−1) + ρ φ̂(k) / (λ + φ̂(k)²) · er(k)                                (eq. 24)
//   u(k) clamped to [u_min, u_max]; the clamped u is the stored state, so the incremental
//   law cannot wind up, and Δu in eq. (23) is the applied increment.
// X_r(k+1) of eq. (24) is taken as the current reference y_r(k): the impedance controller
// produces x_r once per tick and nothing looks one tick ahead.
// Parameter self-adjustment (eq. 25), g(k) = |(er(k) − er(k−1))/T · er(k)|:
//   paper:   η −= g, ρ += g, ve(k+1) = ve − g, μ −= ve(k)·er, λ += ve(k+1)·er, as printed
//            (DESIGN.md §4.7: drives η and λ negative within a few steps);
//   working: the same updates times `adapt_gain`, then η, ρ ∈ [eta_min|rho_min, 1],
//            μ ∈ [mu_min, mu_max], λ ∈ [lambda_min, lambda_max], ve ∈ [−ve_max, ve_max].
// y in the loop's unit (the block scales rad to rad or deg), u dimensionless.
#pragma once

#include <array>
#include <span>

namespace pneuma::mfac {

enum class Mode { working, paper };

struct MfacParams {
  Mode mode = Mode::working;
  double eta = 1.0, mu = 1.0, rho = 0.1, lambda = 0.1, ve = 1.0;  ///< initial values (paper §IV)
  double phi0 = 1.0;     ///< φ̂(1), the reset value; its sign is the plant's sign
  double epsilon = 1e-5;
  double u_min = -1.0, u_max = 1.0;
  double period_s = 1e-3;
  double adapt_gain = 0.0;  ///< working: scale of eq. (25)'s updates (0 = fixed parameters)
  double eta_min = 0.01, rho_min = 0.01;
  double mu_min = 1e-3, mu_max = 10.0;
  double lambda_min = 1e-3, lambda_max = 10.0;
  double ve_max = 10.0;
};

class PsaMfac {
 public:
  PsaMfac() = default;
  explicit PsaMfac(const MfacParams& p) : p_(p) { reset(); }

  /// One tick: returns u(k).
  double step(double y_ref, double y) noexcept;
  void reset() noexcept;

  double phi() const noexcept { return s_[kPhi]; }
  double u() const noexcept { return s_[kU]; }
  double eta() const noexcept { return s_[kEta]; }
  double rho() const noexcept { return s_[kRho]; }
  double mu() const noexcept { return s_[kMu]; }
  double lambda() const noexcept { return s_[kLambda]; }
  double ve() const noexcept { return s_[kVe]; }
  const MfacParams& params() const noexcept { return p_; }

  /// The whole state as plain doubles (hot-swap handover, inspection), in the order
  /// φ̂, u(k−1), Δu(k−1), y(k−1), er(k−1), η, ρ, μ, λ, ve, started.
  enum Index { kPhi, kU, kDu, kYPrev, kErPrev, kEta, kRho, kMu, kLambda, kVe, kStarted, kStateSize };
  std::span<double> state() noexcept { return s_; }

 private:
  MfacParams p_;
  std::array<double, kStateSize> s_{};
};

}  // namespace pneuma::mfac
