// Conventional impedance controller (eq. 3–7): F_e = F − F_r drives
//   M_d Δẍ' + C_d Δẋ' + K_d Δx' = F_e                       (eq. 4–6)
// through the exactly discretised LinearElement, and x_r follows eq. (7) (reference_law.hpp).
//   mode working: the element runs only in contact and restarts from rest at each contact
//                 (DESIGN.md §4.2: the impedance state is reset outside contact); a dynamic
//                 element's output is read at the end of the hold interval, Δx'(k) =
//                 C x(k+1) + D F_e(k), as in impedance.hammerstein (the static element of the
//                 paper, M_d = C_d = 0, is the same either way);
//   mode paper:   the element runs on every tick with F_e = F − F_r, contact only switches
//                 x_r between eq. (7)'s two branches; Δx'(k) = C x(k) + D F_e(k).
// Parameters in SI (N/m, N·s/m, N·s²/m); internally in settings.length_scale units.
#pragma once

#include "impedance/linear_element.hpp"
#include "impedance/reference_law.hpp"
#include "impedance/step_result.hpp"

namespace pneuma::impedance {

class ConventionalImpedance {
 public:
  ConventionalImpedance() = default;
  /// m_d [N·s²/m], c_d [N·s/m], k_d [N/m]; throws std::invalid_argument.
  ConventionalImpedance(const ImpedanceSettings& s, double m_d, double c_d, double k_d, double period_s);

  StepResult step(double x_p, double x, double force, double force_ref, bool contact) noexcept;
  void reset() noexcept { element_.reset(); }
  /// At rest at Δx' = dx_m (m) (a swap from another controller).
  void start_from(double dx_m) noexcept {
    const double d = dx_m * s_.length_scale;
    if (element_.order() == ElementOrder::second_order) element_.state() << 0.0, element_.m() * d;
    else if (element_.order() == ElementOrder::first_order) element_.state() << 0.0, d;
  }

  const LinearElement& element() const noexcept { return element_; }
  LinearElement& element() noexcept { return element_; }
  const ImpedanceSettings& settings() const noexcept { return s_; }

 private:
  ImpedanceSettings s_;
  LinearElement element_;
};

}  // namespace pneuma::impedance
