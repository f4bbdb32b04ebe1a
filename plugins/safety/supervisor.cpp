#include "safety/supervisor.hpp"

#include <cmath>
#include <cstring>

namespace pneuma::safety {

const char* reason_text(Reason r) noexcept {
  switch (r) {
    case Reason::none: return "none";
    case Reason::non_finite: return "safety: non-finite input (NaN or Inf)";
    case Reason::force_limit: return "safety: contact force above the limit";
    case Reason::angle_range: return "safety: joint angle out of range";
    case Reason::stale_sensor: return "safety: stale sensor (value unchanged)";
  }
  return "safety: unknown";
}

void Supervisor::clear() noexcept {
  latched_ = Reason::none;
  reset_requested_ = false;
  just_tripped_ = false;
  have_last_ = false;
  unchanged_ = 0;
}

Reason Supervisor::evaluate(double force_n, std::span<const double> theta,
                            std::span<const double> sensor, std::span<const double> extra) noexcept {
  bool finite = std::isfinite(force_n);
  for (double v : theta) finite = finite && std::isfinite(v);
  for (double v : sensor) finite = finite && std::isfinite(v);
  for (double v : extra) finite = finite && std::isfinite(v);

  // Staleness is tracked on every tick, healthy or not.
  const std::size_t n = sensor.size() < kMaxSensor ? sensor.size() : kMaxSensor;
  if (have_last_ && n > 0 && std::memcmp(sensor.data(), last_sensor_.data(), n * sizeof(double)) == 0)
    ++unchanged_;
  else
    unchanged_ = 0;
  if (n > 0) std::memcpy(last_sensor_.data(), sensor.data(), n * sizeof(double));
  have_last_ = true;

  if (!finite) return Reason::non_finite;
  if (force_n > limits_.force_limit_n) return Reason::force_limit;
  for (std::size_t i = 0; i < theta.size() && i < 2; ++i)
    if (theta[i] < limits_.theta_min_rad[i] || theta[i] > limits_.theta_max_rad[i]) return Reason::angle_range;
  if (limits_.stale_ticks > 0 && unchanged_ >= limits_.stale_ticks) return Reason::stale_sensor;
  return Reason::none;
}

Reason Supervisor::step(double force_n, std::span<const double> theta, std::span<const double> sensor,
                        std::span<const double> extra) noexcept {
  const Reason now = evaluate(force_n, theta, sensor, extra);
  just_tripped_ = false;
  if (reset_requested_) {
    reset_requested_ = false;
    if (now == Reason::none) latched_ = Reason::none;
  }
  if (latched_ == Reason::none && now != Reason::none) {
    latched_ = now;
    just_tripped_ = true;
  }
  return latched_;
}

}  // namespace pneuma::safety
