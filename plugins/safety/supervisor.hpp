// The safety supervisor's decision logic (no framework types): trips, latches, resets.
// Trip conditions, first match wins (so a NaN force is reported as non-finite):
//   1 non_finite    any input value is NaN or ±Inf
//   2 force_limit   F > force_limit
//   3 angle_range   θ_i outside [theta_min_i, theta_max_i]
//   4 stale_sensor  the monitored sensor vector has not changed (bit for bit) for
//                   stale_ticks consecutive ticks (0 = check off)
// A trip latches until reset() is called (the block calls it on a rising edge of its
// `reset` input) and then clears only if no condition holds on that tick.
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace pneuma::safety {

enum class Reason : std::int64_t { none = 0, non_finite = 1, force_limit = 2, angle_range = 3, stale_sensor = 4 };

/// Static strings for fault() and the log.
const char* reason_text(Reason r) noexcept;

struct Limits {
  double force_limit_n = 20.0;
  std::array<double, 2> theta_min_rad{-0.7, -0.7};
  std::array<double, 2> theta_max_rad{0.7, 0.7};
  std::int64_t stale_ticks = 0;
};

class Supervisor {
 public:
  static constexpr std::size_t kMaxSensor = 16;

  Supervisor() = default;
  explicit Supervisor(const Limits& l) : limits_(l) {}

  /// Evaluate this tick's inputs; returns the latched reason (none while healthy).
  /// `sensor` (≤ kMaxSensor values) is both checked for non-finite values and watched
  /// for staleness; `extra` is only checked for non-finite values.
  Reason step(double force_n, std::span<const double> theta, std::span<const double> sensor,
              std::span<const double> extra) noexcept;
  /// Request a reset: clears the latch on the next step() unless a condition still holds.
  void reset() noexcept { reset_requested_ = true; }
  void clear() noexcept;

  bool tripped() const noexcept { return latched_ != Reason::none; }
  Reason reason() const noexcept { return latched_; }
  /// True on the step() that tripped.
  bool just_tripped() const noexcept { return just_tripped_; }

 private:
  Reason evaluate(double force_n, std::span<const double> theta, std::span<const double> sensor,
                  std::span<const double> extra) noexcept;

  Limits limits_;
  Reason latched_ = Reason::none;
  bool reset_requested_ = false;
  bool just_tripped_ = false;
  std::array<double, kMaxSensor> last_sensor_{};
  bool have_last_ = false;
  std::int64_t unchanged_ = 0;
};

}  // namespace pneuma::safety
