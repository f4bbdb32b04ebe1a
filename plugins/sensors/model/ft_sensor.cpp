#include "sensors/model/ft_sensor.hpp"

#include <algorithm>
#include <cmath>

namespace pneuma::sensors {

void FtSensor::configure(const FtParams& p, std::uint64_t seed) {
  p_ = p;
  p_.delay_ticks = std::clamp(p_.delay_ticks, 0, kMaxDelay);
  seed_ = seed;
  reset();
}

void FtSensor::reset() {
  rng_.reseed(seed_);
  for (auto& g : gain_) g = 1.0 + p_.accuracy * (2.0 * rng_.uniform() - 1.0);
  for (auto& w : ring_) w.fill(0.0);
  head_ = 0;
}

FtReading FtSensor::measure(const std::array<double, 6>& wrench) {
  ring_[head_] = wrench;
  const int n = p_.delay_ticks + 1;
  const auto& w = ring_[(head_ + n - p_.delay_ticks) % n];  // the sample of d ticks ago
  head_ = (head_ + 1) % n;
  FtReading r;
  for (int i = 0; i < 6; ++i) {
    const double sigma = i < 3 ? p_.force_noise_std : p_.torque_noise_std;
    double x = gain_[i] * w[i] + p_.bias[i];
    if (sigma > 0.0) x += sigma * rng_.normal();
    if (x > p_.range[i] || x < -p_.range[i]) {
      r.saturated = true;
      x = std::clamp(x, -p_.range[i], p_.range[i]);
    }
    r.wrench[i] = x;
  }
  r.force = std::sqrt(r.wrench[0] * r.wrench[0] + r.wrench[1] * r.wrench[1] + r.wrench[2] * r.wrench[2]);
  return r;
}

}  // namespace pneuma::sensors
