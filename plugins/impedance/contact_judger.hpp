// The contact judger: decides which branch of eq. (7) the impedance controller takes.
//   mode paper:   contact ⇔ F ≠ 0 (eq. 7 as printed; chatters at F_r = 0 and never
//                 releases while F_r > 0 holds the end effector on the surface);
//   mode working: latched with hysteresis (DESIGN.md §4.2). Enter when F > enter while
//                 the plan is not retreating (d·Δx_p ≥ 0), remembering the measured and
//                 the planned positions there, x_in and x_p,in. Leave when
//                   the plan no longer asks for contact: it is behind both where contact
//                   began and where the end effector is, d·(x_p − x_p,in) < −leave_m and
//                   d·(x_p − x) < −leave_m, or
//                   the surface is gone: F < release and d·(x_r − x_in) < −leave_m (at
//                   F_r = 0, x_r = x − Δx' follows the wrist when it falls away).
// Why these comparisons: at entry the inner loop's tracking error can put the plan a
// little behind x, and F < F_r puts x_r = x − Δx' ahead of both, so a rule on x_p − x or
// x_p − x_r alone releases on the next tick and re-enters on the one after; the plan
// compared with its own entry point does not. A moving surface that pushes the wrist back
// keeps x behind the plan, so the contact holds while the plan still reaches it. And a
// plan that is retreating does not re-enter while the withdrawing wrist still feels the
// force it was holding.
#pragma once

#include <array>
#include <span>

namespace pneuma::impedance {

class ContactJudger {
 public:
  enum class Mode { working, paper };
  ContactJudger() = default;
  ContactJudger(Mode mode, double enter_n, double release_n, double leave_m, double direction)
      : mode_(mode), enter_n_(enter_n), release_n_(release_n), leave_m_(leave_m), direction_(direction) {}

  /// x_p, x and x_r_prev in m along the contact axis (x_r: the controller's previous output).
  bool step(double force, double x_p, double x, double x_r_prev) noexcept {
    if (mode_ == Mode::paper) {
      contact_ = force != 0.0;
    } else if (!contact_) {
      const bool retreating = started_ && direction_ * (x_p - pos_[kPlanPrev]) < 0.0;
      contact_ = force > enter_n_ && !retreating;
      if (contact_) {
        pos_[kIn] = x;
        pos_[kPlanIn] = x_p;
      }
    } else {
      const bool plan_retreated =
          direction_ * (x_p - pos_[kPlanIn]) < -leave_m_ && direction_ * (x_p - x) < -leave_m_;
      const bool surface_gone = force < release_n_ && direction_ * (x_r_prev - pos_[kIn]) < -leave_m_;
      contact_ = !(plan_retreated || surface_gone);
    }
    pos_[kPlanPrev] = x_p;
    started_ = true;
    return contact_;
  }
  bool contact() const noexcept { return contact_; }
  void reset() noexcept {
    contact_ = started_ = false;
    pos_.fill(0.0);
  }
  bool& latched() noexcept { return contact_; }
  /// [x_in, x_p,in, x_p(k−1)] for a hot-swap.
  std::span<double> positions() noexcept { return pos_; }

 private:
  enum { kIn, kPlanIn, kPlanPrev };
  Mode mode_ = Mode::working;
  double enter_n_ = 0.1, release_n_ = 0.05;
  double leave_m_ = 0.0;
  double direction_ = 1.0;
  bool contact_ = false, started_ = false;
  std::array<double, 3> pos_{};  ///< x_in, x_p,in, x_p(k−1)
};

}  // namespace pneuma::impedance
