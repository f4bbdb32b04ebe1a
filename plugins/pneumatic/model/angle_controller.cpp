#include "pneumatic/model/angle_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pneuma::pneumatic {

void AxisController::configure(const AngleLoopParams& p, const model::AntagonistPair& pair) {
  p_ = p;
  pair_ = pair;
  a_d_ = -std::expm1(-2.0 * std::numbers::pi * p.derivative_hz * p.tick_s);
  a_fade_ = p.contact_fade > 0.0 ? -std::expm1(-p.tick_s / p.contact_fade) : 1.0;
  reset();
}

void AxisController::reset() { s_.fill(0.0); }

AxisCommand AxisController::step(double theta_ref, double theta, double gravity_torque, bool contact) noexcept {
  const PidGains& g = contact ? p_.contact : p_.free;
  const double t = p_.tick_s;
  const double e = theta_ref - theta;
  if (s_[kStarted] == 0.0) {
    s_[kPos] = theta_ref;
    s_[kVel] = 0.0;
    s_[kEPrev] = e;
    s_[kMotion] = 0.0;
    s_[kStarted] = 1.0;
  }
  // Reference derivatives: ẍ = ω²(θ_r − x) − 2ω ẋ (critically damped), semi-implicit Euler.
  // In contact the filter is held at θ_r at rest, so that it starts afresh when the contact
  // ends (θ_r then jumps back to the plan).
  const double w = 2.0 * std::numbers::pi * p_.reference_hz;
  double motion = 0.0;
  if (contact) {
    s_[kPos] = theta_ref;
    s_[kVel] = 0.0;
    s_[kMotion] *= 1.0 - a_fade_;  // what the free-space feedforward last gave, fading out
    motion = s_[kMotion];
  } else {
    const double acc = w * w * (theta_ref - s_[kPos]) - 2.0 * w * s_[kVel];
    s_[kVel] += t * acc;
    s_[kPos] += t * s_[kVel];
    const double slip = std::clamp(s_[kVel] / p_.friction_speed, -1.0, 1.0);
    const double dry = p_.coulomb + p_.p_mean * pair_.friction_per_pa(theta_ref);
    motion = p_.inertia * acc + p_.viscous * s_[kVel] + dry * slip;
    s_[kMotion] = motion;
  }

  s_[kDe] += a_d_ * ((e - s_[kEPrev]) / t - s_[kDe]);
  s_[kEPrev] = e;

  const double ff = motion - gravity_torque;
  AxisCommand out;
  out.torque = ff + g.kp * e + s_[kIntegral] + g.kd * s_[kDe];
  out.p = pair_.pressures(theta_ref, out.torque, p_.p_mean, p_.p_min, p_.p_max);
  // Integrate unless the pair is saturated in the direction the error pushes.
  const double di = g.ki * e * t;
  const bool pushing_into_limit = out.p.saturated && (di > 0.0) == (out.torque > out.p.torque);
  if (!pushing_into_limit && std::abs(e) < p_.i_band) s_[kIntegral] = std::clamp(s_[kIntegral] + di, -p_.i_limit, p_.i_limit);
  return out;
}

}  // namespace pneuma::pneumatic
