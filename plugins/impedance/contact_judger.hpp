// The contact judger: decides which branch of eq. (7) the impedance controller takes.
//   mode paper:   contact ⇔ F ≠ 0 (eq. 7 as printed; chatters at F_r = 0 and never
//                 releases while F_r > 0 holds the end effector on the surface);
//   mode working: latched with hysteresis (DESIGN.md §4.2): enter when F > enter_n;
//                 leave when the plan retreats behind the reference,
//                 d·(x_p − x_r) < −leave_m, with x_r the controller's previous output.
#pragma once

namespace pneuma::impedance {

class ContactJudger {
 public:
  enum class Mode { working, paper };
  ContactJudger() = default;
  ContactJudger(Mode mode, double enter_n, double leave_m, double direction)
      : mode_(mode), enter_n_(enter_n), leave_m_(leave_m), direction_(direction) {}

  /// x_p and x_r_prev in m along the contact axis.
  bool step(double force, double x_p, double x_r_prev) noexcept {
    if (mode_ == Mode::paper) {
      contact_ = force != 0.0;
    } else if (!contact_) {
      contact_ = force > enter_n_;
    } else {
      contact_ = !(direction_ * (x_p - x_r_prev) < -leave_m_);
    }
    return contact_;
  }
  bool contact() const noexcept { return contact_; }
  void reset() noexcept { contact_ = false; }
  bool& latched() noexcept { return contact_; }

 private:
  Mode mode_ = Mode::working;
  double enter_n_ = 0.1;
  double leave_m_ = 0.0;
  double direction_ = 1.0;
  bool contact_ = false;
};

}  // namespace pneuma::impedance
