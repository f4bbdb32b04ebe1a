#include "impedance/hammerstein_impedance.hpp"

#include <stdexcept>

#include "impedance/lyapunov.hpp"

namespace pneuma::impedance {

HammersteinImpedance::HammersteinImpedance(const HammersteinSettings& s, const model::ElementParams& si,
                                           double period_s)
    : s_(s), period_s_(period_s) {
  if (!(si.m > 0.0 && si.c > 0.0 && si.k > 0.0))
    throw std::invalid_argument("the Hammerstein linear element needs K_d, C_d, M_d > 0 (eq. 8, 15)");
  element_ = model::LinearElement(si.in_length_unit(s.base.length_scale), period_s);
  gamma_ = s.gamma_scale * (s.gamma_rule == GammaRule::values ? s.gamma_values : model::gamma_eq26(element_.params()));
  s_.law.rates *= s.gamma_scale;
  p_ = solve_lyapunov(element_.a(), Eigen::Matrix2d::Identity());
  alpha_ = s.alpha0;
  split_a_ = -std::expm1(-period_s / s.law.split_s);
}

void HammersteinImpedance::start_from(double dx_m) noexcept {
  const double d = dx_m * s_.base.length_scale;
  element_.rest_at(d);
  dx_prev_ = d;
}

void HammersteinImpedance::reset() noexcept {
  element_.reset();
  alpha_ = s_.alpha0;
  dx_prev_ = 0.0;
  noise_.reset();
  in_contact_ = 0.0;
}

StepResult HammersteinImpedance::step(double x_p, double x, double force, double force_ref,
                                      bool contact) noexcept {
  StepResult r;
  r.fe = force - force_ref;
  if (s_.base.mode == Mode::paper) {
    const double dx = element_.output(0.0);  // second order: no feedthrough (eq. 11, D = 0)
    alpha_ = project_eq21(adapt_eq20(alpha_, gamma_, r.fe, dx, dx_prev_, element_.params(), period_s_));
    element_.advance(model::static_map(alpha_, r.fe));
    dx_prev_ = dx;
    r.dx = dx / s_.base.length_scale;
    r.x_r = reference(s_.base, contact, x_p, x, r.dx);
    return r;
  }
  const double dz = std::max(s_.law.dead_zone_n, s_.law.noise_factor * noise_.update(force));
  if (contact) {
    if (in_contact_ == 0.0) {
      alpha_[3] = s_.alpha0[3];
      split_ = ErrorSplit{r.fe, r.fe, 0.0};
    }
    split_.update(r.fe, split_a_);
    in_contact_ = 1.0;
    const bool touching = force > std::max(s_.law.touch_n, 2.0 * dz);  // else no error to learn from
    alpha_ = project_working(working_step(alpha_, s_.alpha0, s_.law, split_, dz, touching, period_s_), s_.law.bounds);
    element_.advance(model::static_map(alpha_, r.fe));
    dx_prev_ = element_.output(0.0);
    r.dx = dx_prev_ / s_.base.length_scale;
  } else {
    element_.reset();
    dx_prev_ = 0.0;
    in_contact_ = 0.0;
    if (s_.outside == OutsideContact::reset) alpha_ = s_.alpha0;
  }
  r.x_r = reference(s_.base, contact, x_p, x, r.dx);
  return r;
}

}  // namespace pneuma::impedance
