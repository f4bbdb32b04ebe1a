// Conventional impedance controller (eq. 3–7): F_e = F − F_r drives
//   M_d Δẍ' + C_d Δẋ' + K_d Δx' = F_e                       (eq. 4–6)
// through the exactly discretised linear element of pneuma's domain model
// (pneuma/model/linear_element.hpp), and x_r follows eq. (7) (reference_law.hpp).
//   mode working: the element runs only in contact and restarts from rest at each contact
//                 (DESIGN.md §4.2: the impedance state is reset outside contact); a dynamic
//                 element's output is read at the end of the hold interval, Δx'(k) =
//                 C x(k+1) + D F_e(k), as in impedance.hammerstein (the static element of the
//                 paper, M_d = C_d = 0, is the same either way);
//   mode paper:   the element runs on every tick with F_e = F − F_r, contact only switches
//                 x_r between eq. (7)'s two branches; Δx'(k) = C x(k) + D F_e(k).
// Parameters (M_d, C_d, K_d) in SI (N·s²/m, N·s/m, N/m); the element runs in
// settings.length_scale units (converted once, ElementParams::in_length_unit).
#pragma once

#include "impedance/reference_law.hpp"
#include "impedance/step_result.hpp"
#include "pneuma/model/linear_element.hpp"

namespace pneuma::impedance {

class ConventionalImpedance {
 public:
  ConventionalImpedance() = default;
  /// (M_d, C_d, K_d) in SI; throws std::invalid_argument.
  ConventionalImpedance(const ImpedanceSettings& s, const model::ElementParams& si, double period_s);

  StepResult step(double x_p, double x, double force, double force_ref, bool contact) noexcept;
  void reset() noexcept { element_.reset(); }
  /// At rest at Δx' = dx_m (m) (a swap from another controller).
  void start_from(double dx_m) noexcept { element_.rest_at(dx_m * s_.length_scale); }

  const model::LinearElement& element() const noexcept { return element_; }
  model::LinearElement& element() noexcept { return element_; }
  const ImpedanceSettings& settings() const noexcept { return s_; }

 private:
  ImpedanceSettings s_;
  model::LinearElement element_;
};

}  // namespace pneuma::impedance
