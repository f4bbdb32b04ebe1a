// The contact judger: decides which branch of eq. (7) the impedance controller takes.
//   mode paper:   contact ⇔ F ≠ 0 (eq. 7 as printed; chatters at F_r = 0 and never
//                 releases while F_r > 0 holds the end effector on the surface);
//   mode working: latched with hysteresis (DESIGN.md §4.2). Enter when F > enter while
//                 the plan is ahead of the end effector or not retreating, remembering the
//                 planned position there, x_p,in. While in contact, x_s is the measured
//                 position of the last tick with F ≥ release (where the surface was last
//                 felt). Leave when
//                   the plan no longer asks for contact: it is behind both where contact
//                   began and where the end effector is, d·(x_p − x_p,in) < −leave_m and
//                   d·(x_p − x) < −leave_m, or
//                   the surface is gone: for release_ticks ticks in a row, F < release, the
//                   reference does not lead the end effector back, d·(x_r − x) ≤ 0 (both of
//                   the previous tick: a wrist that falls away leaves x_r(k−1) ahead of x(k)), and it
//                   has fallen behind the last-felt point, d·(x_r − x_s) < −release_m
//                   (the time rides out the bounce after a hard impact, while an element
//                   with dynamics, the HA's, still holds x_r back). This is the F_r = 0 case: there
//                   x_r = x − Δx' follows the wrist when it falls away. With F_r > 0 the
//                   impedance itself leads a bounced wrist back (Δx' < 0 at F = 0), so a
//                   bounce after an impact is no release. release_m must exceed the
//                   penetration at the release force, or a wrist that settles at F = 0 on
//                   the surface would be let go; x_s follows a moving surface that pushes
//                   the wrist back, so a soft surface felt faintly is not taken for a lost one.
// Why these comparisons: at entry the inner loop's tracking error can put the plan a
// little behind x, and F < F_r puts x_r = x − Δx' ahead of both, so a rule on x_p − x or
// x_p − x_r alone releases on the next tick and re-enters on the one after; the plan
// compared with its own entry point does not. A moving surface that pushes the wrist back
// keeps x behind the plan, so the contact holds while the plan still reaches it. A plan
// that is retreating behind the wrist does not re-enter while the withdrawing wrist still
// feels the force it was holding; a plan ahead of the wrist always does, so that a surface
// the wrist runs into is never met under position control.
#pragma once

#include <array>
#include <span>

namespace pneuma::impedance {

class ContactJudger {
 public:
  enum class Mode { working, paper };
  ContactJudger() = default;
  /// release_ticks: how many consecutive ticks the surface must seem gone before leaving.
  ContactJudger(Mode mode, double enter_n, double release_n, double leave_m, double release_m, int release_ticks,
                double direction)
      : mode_(mode), enter_n_(enter_n), release_n_(release_n), leave_m_(leave_m), release_m_(release_m),
        release_ticks_(release_ticks), direction_(direction) {}

  /// x_p, x and x_r_prev in m along the contact axis (x_r: the controller's previous output).
  bool step(double force, double x_p, double x, double x_r_prev) noexcept {
    if (mode_ == Mode::paper) {
      contact_ = force != 0.0;
    } else if (!contact_) {
      const bool retreating = started_ && direction_ * (x_p - pos_[kPlanPrev]) < 0.0;
      const bool plan_ahead = direction_ * (x_p - x) > 0.0;
      contact_ = force > enter_n_ && (plan_ahead || !retreating);
      if (contact_) {
        pos_[kIn] = x;
        pos_[kPlanIn] = x_p;
        pos_[kGone] = 0.0;
      }
    } else {
      const bool plan_retreated =
          direction_ * (x_p - pos_[kPlanIn]) < -leave_m_ && direction_ * (x_p - x) < -leave_m_;
      if (force >= release_n_) pos_[kIn] = x;  // the surface is where it was last felt
      // x_r(k−1) against x(k−1): what the controller asked relative to where the wrist was
      const bool seems_gone = force < release_n_ && direction_ * (x_r_prev - pos_[kXPrev]) <= 0.0 &&
                              direction_ * (x_r_prev - pos_[kIn]) < -release_m_;
      pos_[kGone] = seems_gone ? pos_[kGone] + 1.0 : 0.0;
      contact_ = !(plan_retreated || pos_[kGone] >= release_ticks_);
    }
    pos_[kPlanPrev] = x_p;
    pos_[kXPrev] = x;
    started_ = true;
    return contact_;
  }
  bool contact() const noexcept { return contact_; }
  void reset() noexcept {
    contact_ = started_ = false;
    pos_.fill(0.0);
  }
  bool& latched() noexcept { return contact_; }
  /// [x_s, x_p,in, x_p(k−1), x(k−1), ticks gone] for a hot-swap.
  std::span<double> positions() noexcept { return pos_; }

 private:
  enum { kIn, kPlanIn, kPlanPrev, kXPrev, kGone };
  Mode mode_ = Mode::working;
  double enter_n_ = 0.1, release_n_ = 0.05;
  double leave_m_ = 0.0, release_m_ = 1e-3;
  int release_ticks_ = 1;
  double direction_ = 1.0;
  bool contact_ = false, started_ = false;
  std::array<double, 5> pos_{};  ///< x_s, x_p,in, x_p(k−1), x(k−1), ticks the surface has seemed gone
};

}  // namespace pneuma::impedance
