#include "impedance/conventional_impedance.hpp"

namespace pneuma::impedance {

ConventionalImpedance::ConventionalImpedance(const ImpedanceSettings& s, const model::ElementParams& si,
                                             double period_s)
    : s_(s), element_(si.in_length_unit(s.length_scale), period_s) {}

StepResult ConventionalImpedance::step(double x_p, double x, double force, double force_ref,
                                       bool contact) noexcept {
  StepResult r;
  r.fe = force - force_ref;
  if (s_.mode == Mode::paper) {  // the element's output at the start of the hold interval
    r.dx = element_.output(r.fe) / s_.length_scale;
    element_.advance(r.fe);
  } else if (contact) {  // at its end (hammerstein_impedance.hpp): no tick of delay
    element_.advance(r.fe);
    r.dx = element_.output(r.fe) / s_.length_scale;
  } else {
    element_.reset();
  }
  r.x_r = reference(s_, contact, x_p, x, r.dx);
  return r;
}

}  // namespace pneuma::impedance
