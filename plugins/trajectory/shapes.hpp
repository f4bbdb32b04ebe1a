// Reference trajectories θ(t) for one joint axis. t is the block's time since `start`
// (computed from the integer tick, never accumulated). Before start: the value the
// shape starts from (c + A sin φ for sine, the low level c − A for the square waves, c).
//   sine:          θ = c + A sin(ω t + φ)           (paper §IV: A = π/9, ω = π/6 rad/s)
//   square:        θ = c + A square(ω t, duty)      (MATLAB square: +1 for the first duty %
//                  of each 2π period, −1 after; paper §V: A = π/12, ω = π/2, 50 %, c = π/12)
//   step:          θ = c + A for t ≥ 0
//   ramp:          θ = c + A min(1, t / t_ramp)
//   smooth_square: the square wave with each edge replaced by the quintic
//                  10σ³ − 15σ⁴ + 6σ⁵ over `transition` seconds (σ = time into the edge /
//                  transition), starting at the edge and from the low level at t = 0:
//                  position, velocity and acceleration continuous, jerk bounded by
//                  60·2A / transition³ (= max_jerk()).
// Units: rad, s, rad/s.
#pragma once

namespace pneuma::trajectory {

enum class Shape { sine, square, step, ramp, smooth_square };

struct ShapeParams {
  Shape shape = Shape::sine;
  double amplitude = 0.0;    ///< A, rad
  double offset = 0.0;       ///< c, rad
  double omega = 1.0;        ///< ω, rad/s (sine, square, smooth_square)
  double phase = 0.0;        ///< φ, rad (sine)
  double duty = 50.0;        ///< %, (0, 100) (square, smooth_square)
  double ramp_time = 1.0;    ///< s (ramp)
  double transition = 0.2;   ///< s (smooth_square); must fit in each half period
};

double evaluate(const ShapeParams& p, double t) noexcept;

/// The smooth square's largest |jerk|, rad/s³.
double max_jerk(const ShapeParams& p) noexcept;

}  // namespace pneuma::trajectory
