#include "valve_pwm/model/pwm.hpp"

#include <algorithm>
#include <cmath>

namespace pneuma::valve_pwm {

void Pwm::configure(int period_ticks, int min_pulse_ticks) {
  period_ = std::max(1, period_ticks);
  min_pulse_ = std::clamp(min_pulse_ticks, 0, period_ / 2);
  reset();
}

int pulse_ticks(double duty, int period, int min_pulse) {
  const double d = std::isnan(duty) ? 0.0 : std::clamp(duty, 0.0, 1.0);
  int n = static_cast<int>(std::lround(d * period));
  if (n > 0 && n < min_pulse) n = 2 * n >= min_pulse ? min_pulse : 0;
  const int gap = period - n;
  if (gap > 0 && gap < min_pulse) n = 2 * gap >= min_pulse ? period - min_pulse : period;
  return n;
}

int Pwm::on_ticks(double duty) const { return pulse_ticks(duty, period_, min_pulse_); }

void ModePwm::configure(int period_ticks, int min_pulse_ticks) {
  period_ = std::max(1, period_ticks);
  min_pulse_ = std::clamp(min_pulse_ticks, 0, period_ / 2);
  reset();
}

ModePwm::Valves ModePwm::step(const Commands& command) {
  if (phase_ == 0)
    for (int i = 0; i < 4; ++i) {
      const double u = std::isnan(command[i]) ? 0.0 : std::clamp(command[i], -1.0, 1.0);
      on_[i] = pulse_ticks(std::abs(u), period_, min_pulse_);
      vent_[i] = u < 0.0;
    }
  Valves v{};
  for (int i = 0; i < 4; ++i) v[2 * i + (vent_[i] ? 1 : 0)] = phase_ < on_[i];
  phase_ = (phase_ + 1) % period_;
  return v;
}

Pwm::Valves Pwm::step(const Duties& duty) {
  if (phase_ == 0)
    for (int k = 0; k < 8; ++k) on_[k] = on_ticks(duty[k]);
  Valves v{};
  for (int k = 0; k < 8; ++k) v[k] = k % 2 == 0 ? phase_ < on_[k] : phase_ >= period_ - on_[k];
  phase_ = (phase_ + 1) % period_;
  return v;
}

}  // namespace pneuma::valve_pwm
