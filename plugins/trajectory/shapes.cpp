#include "trajectory/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pneuma::trajectory {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

/// Phase in [0, 2π) of ω t.
double wrapped_phase(double omega, double t) noexcept {
  const double ph = std::fmod(omega * t, kTwoPi);
  return ph < 0 ? ph + kTwoPi : ph;
}

double quintic(double sigma) noexcept {
  const double s = std::clamp(sigma, 0.0, 1.0);
  return s * s * s * (10 + s * (-15 + 6 * s));
}

}  // namespace

double evaluate(const ShapeParams& p, double t) noexcept {
  if (t < 0) {
    switch (p.shape) {
      case Shape::sine: return p.offset + p.amplitude * std::sin(p.phase);
      case Shape::square:
      case Shape::smooth_square: return p.offset - p.amplitude;
      case Shape::step:
      case Shape::ramp: break;
    }
    return p.offset;
  }
  switch (p.shape) {
    case Shape::sine: return p.offset + p.amplitude * std::sin(p.omega * t + p.phase);
    case Shape::square: {
      const bool high = wrapped_phase(p.omega, t) < kTwoPi * p.duty / 100.0;
      return p.offset + (high ? p.amplitude : -p.amplitude);
    }
    case Shape::step: return p.offset + p.amplitude;
    case Shape::ramp: return p.offset + p.amplitude * std::min(1.0, t / p.ramp_time);
    case Shape::smooth_square: {
      // Rising edge from −A at phase 0, falling edge from +A at the duty point.
      const double tau = wrapped_phase(p.omega, t) / p.omega;  // s into the period
      const double t_fall = kTwoPi / p.omega * p.duty / 100.0;
      const double level = tau < t_fall ? -1.0 + 2.0 * quintic(tau / p.transition)
                                        : 1.0 - 2.0 * quintic((tau - t_fall) / p.transition);
      return p.offset + p.amplitude * level;
    }
  }
  return p.offset;
}

double max_jerk(const ShapeParams& p) noexcept {
  // d³/dσ³ of the quintic peaks at σ = 0 and 1 with |60|.
  return 60.0 * 2.0 * std::fabs(p.amplitude) / (p.transition * p.transition * p.transition);
}

}  // namespace pneuma::trajectory
