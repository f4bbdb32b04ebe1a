#include "pneumatic/model/pressure_regulator.hpp"

#include <algorithm>
#include <cmath>

namespace pneuma::pneumatic {

void ChamberRegulator::configure(const RegulatorParams& p) {
  p_ = p;
  p_.delay_ticks = std::clamp(p_.delay_ticks, 0, kMaxDelay);
  p_.min_pulse_ticks = std::max(1, p_.min_pulse_ticks);
  gas_ = p.gas;
  chamber_ = model::Chamber::make(p.gas, p.inlet, p.exhaust);
  reset(0.0);
}

void ChamberRegulator::reset(double p_gauge) {
  p_hat_ = predicted_ = p_gauge + gas_.atmosphere_pa;
  ref_prev_ = ref_rate_ = 0.0;
  started_ = false;
  mode_ = ValveMode::hold;
  in_mode_ = p_.min_pulse_ticks;  // free to start a pulse at once
  history_.fill(ValveMode::hold);
  head_ = 0;
  scale_in_ = scale_out_ = 1.0;
  g_in_ = g_out_ = 0.0;
}

double ChamberRegulator::rate(double p_abs, ValveMode m) const noexcept {
  const double s = m == ValveMode::fill ? scale_in_ : m == ValveMode::vent ? scale_out_ : 0.0;
  return s * chamber_.dpdt(p_abs, p_.volume_m3, 0.0, m == ValveMode::fill, m == ValveMode::vent);
}

ValveMode ChamberRegulator::commanded(int ticks_ago) const noexcept {
  const int n = p_.delay_ticks + 1;
  return history_[static_cast<std::size_t>((head_ - ticks_ago % n + n) % n)];
}

ValveMode ChamberRegulator::step(double p_ref_gauge, double p_meas_gauge, double deadband_pa) noexcept {
  const double atm = gas_.atmosphere_pa, t = p_.tick_s;
  const int d = p_.delay_ticks;
  const double p_meas = p_meas_gauge + atm;
  if (!started_) {
    p_hat_ = p_meas;
    ref_prev_ = p_ref_gauge;
    started_ = true;
  }
  // Innovation: what the one-step prediction missed. Its part along the sensitivities of
  // p̂ to the two valves' flow scales corrects those scales (normalised gradient).
  const double r = p_meas - p_hat_;
  if (p_.learn_rate > 0.0) {
    const double floor2 = p_.learn_floor_pa * p_.learn_floor_pa;
    scale_in_ = std::clamp(scale_in_ + p_.learn_rate * r * g_in_ / (g_in_ * g_in_ + floor2), p_.scale_min, p_.scale_max);
    scale_out_ = std::clamp(scale_out_ + p_.learn_rate * r * g_out_ / (g_out_ * g_out_ + floor2), p_.scale_min, p_.scale_max);
  }
  p_hat_ += p_.observer_gain * r;
  g_in_ *= 1.0 - p_.observer_gain;
  g_out_ *= 1.0 - p_.observer_gain;

  double q = p_hat_;
  for (int j = 0; j < d; ++j) q += t * rate(q, commanded(d - j));
  predicted_ = q;

  ref_rate_ += p_.ref_rate_filter * ((p_ref_gauge - ref_prev_) - ref_rate_);
  ref_prev_ = p_ref_gauge;
  const double e = p_ref_gauge + d * ref_rate_ + atm - q;
  const double rise = t * rate(q, ValveMode::fill), fall = -t * rate(q, ValveMode::vent);
  const int m = p_.min_pulse_ticks;

  ValveMode next = mode_;
  if (in_mode_ >= m) {
    switch (mode_) {
      case ValveMode::fill:
        if (e < 0.5 * rise) next = ValveMode::hold;
        break;
      case ValveMode::vent:
        if (e > -0.5 * fall) next = ValveMode::hold;
        break;
      case ValveMode::hold:
        if (rise > 0.0 && e > deadband_pa + 0.5 * m * rise) next = ValveMode::fill;
        else if (fall > 0.0 && e < -(deadband_pa + 0.5 * m * fall)) next = ValveMode::vent;
        break;
    }
  }
  in_mode_ = next == mode_ ? std::min(in_mode_ + 1, m) : 1;  // only compared with m
  mode_ = next;

  history_[static_cast<std::size_t>(head_)] = mode_;
  const ValveMode acting = commanded(d);  // d = 0: the command just stored acts now
  const double inc = t * rate(p_hat_, acting);
  p_hat_ += inc;
  if (acting == ValveMode::fill) g_in_ += inc / scale_in_;
  if (acting == ValveMode::vent) g_out_ += inc / scale_out_;
  head_ = (head_ + 1) % (d + 1);
  return mode_;
}

}  // namespace pneuma::pneumatic
