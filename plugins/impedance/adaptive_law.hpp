// The working adaptive law of the Hammerstein impedance controller (mode: working), its
// projection and the online contact-stiffness estimate the projection uses (issue 13).
//
// Static map V = Ũ α, Ũ = [e³, e², e, 1], α = [α4, α3, α2, α1], e = F_e = F − F_r (eq. 8, 12).
// Step, once per tick in contact while F > touch (T the period, R = diag rates):
//   α⁺ = Proj_S(k̂)( α + T R ( Ũᵀ dz(e) / ((1 + ‖Ũ‖²)(1 + (e/band)²)) − σ (α − α0) ) )
//   dz(e) = sign(e) max(0, |e| − dead_zone)
// Where it comes from (reduced loop: the inner loop integrates ẋ = −g Δx', the fast
// element gives Δx' ≈ V/K', the environment F = f(x − x_e(t), t) with f increasing):
//   W = ∫_{q_r}^{q} (f(s) − F_r) ds + (g/2K') α̃ᵀ R⁻¹ α̃,  α̃ = α − α*,
//   α* = [0, 0, α2*, −K'ẋ_e/g] (any α2* > 0; α1* is the surface's velocity in V's units).
//   With ẋ_e and α* constant, Ẇ = −(g/K') e V(e; α) − e ẋ_e + (g/K') α̃ᵀ R⁻¹ α̇, and
//   α̇ = R Ũᵀ e cancels the α̃ terms: Ẇ = −(g/K') e α2* e ≤ 0. This is eq. 17's gradient
//   form with the force error in place of Bᵀ P x_st, and with the opposite sign: the
//   printed law regulates the element's state to rest, not the force to F_r (DESIGN §4.6).
// The working step is that gradient made robust: normalised by 1 + ‖Ũ‖² (DESIGN §4.6)
// and by 1 + (e/band)² (a smooth integral separation: large errors are the approach and
// the impact, which the proportional part handles; learning from them winds α1 up), a
// dead zone against the force sensor's noise, σ-modification towards α0 (bounded α under
// any bounded disturbance: |α − α0| ≤ 1/(2σ) per channel), and a projection.
// Projection S(k̂), clamps in the order α2, α4, α3, α1 (with the default rates r3 = r4 = 0
// the set is the box of α1 and α2, the clamp is the Euclidean projection onto it, and the
// Lyapunov decrease survives it for any α2* in the box):
//   |α1| ≤ alpha1_max;  α2_min ≤ α2 ≤ s_max = min(alpha2_max, κ_max / k̂);
//   0 ≤ α4 ≤ min(alpha4_max, (s_max − α2)/(3E²));
//   |α3| ≤ min(alpha3_max, √(3 α2 α4), (s_max − α2 − 3 α4 E²)/(2E)):
// the map is monotone and its slope dV/de stays in [α2 − 2|α3|E, s_max] for |e| ≤ E, so the
// loop stiffness (dV/de)·k never exceeds κ_max: on a first-order inner loop with lag τ the
// sampled loop e(k+1) = (1 − (1 − e^(−T/τ)) k V'(e)/K') e(k) is stable for
// (1 − e^(−T/τ)) κ_max/K' < 2 (K' = 10 N/mm, τ = 20 ms, T = 1 ms: κ_max < 410 N/mm).
// k̂: the one-tick contact stiffness ΔF/Δx from second differences (a moving surface and
// a constant rate drop out), by least squares with forgetting, k̂ = Σ Δ²x Δ²F / Σ (Δ²x)² over
// ticks with |Δ²F| > 4·dead_zone. Force changes the end effector did not cause (the
// environment's own dynamics, its K(t), sensor noise) do not bias it; noise on x (a
// quantised encoder) biases it low, where alpha2_max still holds. The reverse regression,
// Σ(Δ²F)²/Σ Δ²x Δ²F, would be biased high by all of those (measured: 10⁴ N/mm on eq. 27's
// ringing surface, α2 pinned to its floor). 0 until measured (no stiffness bound yet).
// Forces in N, lengths in the caller's unit, k̂ and κ_max in N per that unit.
#pragma once

#include <array>

#include "hammerstein_law.hpp"

namespace pneuma::impedance {

struct WorkingBounds {
  double alpha1_max = 2.0;   ///< N
  double alpha2_min = 0.05;
  double alpha2_max = 3.0;
  double alpha3_max = 1.0;   ///< 1/N
  double alpha4_max = 1.0;   ///< 1/N²
  double error_range = 10.0; ///< E, N: the slope bound holds for |e| <= E
};

struct WorkingLaw {
  Vector4 rates = Vector4(0.0, 0.0, 30.0, 10.0);  ///< [r4, r3, r2, r1], 1/s
  double dead_zone_n = 0.0;   ///< fixed part of the dead zone
  double noise_factor = 3.0;  ///< dead zone = max(dead_zone, noise_factor·σ̂); touch too
  double band_n = 0.4;
  double leak = 0.01;     ///< σ
  double touch_n = 0.05;  ///< adapt only while F > touch (the environment is touched)
  double ringing = 2.0;   ///< weight of the fast error pulling α2 back to α0
  double split_s = 0.02;  ///< time constant of the slow/fast split
  WorkingBounds bounds;
};

/// dz(e) = sign(e) max(0, |e| − width).
double dead_zone(double e, double width) noexcept;

/// The force error and its fast part e − e_slow, e_slow a first-order low-pass (the
/// split between the band the gain can fix and the contact's ringing).
struct ErrorSplit {
  double total = 0.0, slow = 0.0, fast = 0.0;
  /// a = 1 − exp(−T/split).
  void update(double fe, double a) noexcept;
};

/// One unprojected working step (see the file comment) with dead zone `dz`; `touching`:
/// F > touch (else only the σ-modification acts).
Vector4 working_step(const Vector4& alpha, const Vector4& alpha0, const WorkingLaw& law, const ErrorSplit& e,
                     double dz, bool touching, double period_s) noexcept;

/// The projection onto S (see the file comment).
Vector4 project_working(const Vector4& alpha, const WorkingBounds& b) noexcept;

/// The force sensor's noise, online: q tracks the median of |Δ²F| by multiplicative steps
/// (q ← q(1 ± rate), up when |Δ²F| > q), robust to the few large Δ²F of an impact; white
/// noise of std σ gives median |Δ²F| = 0.674·√6·σ, so σ̂ = q / 1.651. A smooth exact force
/// (Δ²F ≈ F̈T², 1 kHz) keeps σ̂ near zero. Runs on every tick, in and out of contact.
class NoiseLevel {
 public:
  void reset() noexcept { s_ = {0.0, 0.0, kFloor, 0.0}; }
  double update(double force) noexcept;
  double sigma() const noexcept { return s_[2] / 1.6510; }
  std::array<double, 4>& state() noexcept { return s_; }

 private:
  static constexpr double kFloor = 1e-9, kRate = 0.01;
  std::array<double, 4> s_{0.0, 0.0, kFloor, 0.0};  ///< F(k−1), F(k−2), q, samples
};

}  // namespace pneuma::impedance
