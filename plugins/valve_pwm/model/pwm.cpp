#include "valve_pwm/model/pwm.hpp"

#include <algorithm>
#include <cmath>

namespace pneuma::valve_pwm {

void Pwm::configure(int period_ticks, int min_pulse_ticks) {
  period_ = std::max(1, period_ticks);
  min_pulse_ = std::clamp(min_pulse_ticks, 0, period_ / 2);
  reset();
}

int Pwm::on_ticks(double duty) const {
  const double d = std::isnan(duty) ? 0.0 : std::clamp(duty, 0.0, 1.0);
  int n = static_cast<int>(std::lround(d * period_));
  if (n > 0 && n < min_pulse_) n = 2 * n >= min_pulse_ ? min_pulse_ : 0;
  const int gap = period_ - n;
  if (gap > 0 && gap < min_pulse_) n = 2 * gap >= min_pulse_ ? period_ - min_pulse_ : period_;
  return n;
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
