// Guarded approach (working mode), part of the control law and not of its block. A surface
// met at speed v is hit with about v·√(k μ) on top of the quasi-static force (k the
// contact's stiffness, μ the reduced mass of the wrist and the surface: DESIGN.md §7),
// within milliseconds, before any valve can act; so only the speed of arrival bounds the
// impact, and x_r moves towards a surface (along `direction`) at no more than
// approach_speed wherever one may be:
// - before any contact, everywhere: the surface's place is not known;
// - after a contact, within approach_zone of where the last contact began (the zone
//   covers how far a hand-held surface wanders between contacts), and farther out at no
//   more than √(v_a² + 2 a d), d the distance to the zone, a = approach_deceleration, so
//   that the reference has slowed to v_a by the time it reaches the zone.
// The reference sets out from the measured position. In contact, away from the surface,
// and with speed 0 (off, or mode paper), x_r passes through; a reference that moves
// slower than the bound passes through unchanged.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace pneuma::impedance {

struct ApproachGuard {
  double speed_m_s = 0.0;  ///< approach_speed v_a; 0: off
  double zone_m = 0.0;     ///< approach_zone
  double decel_m_s2 = 0.0; ///< approach_deceleration a
  double period_s = 0.0;
  double direction = 1.0;  ///< +1: moving along +s approaches the surface
  /// [x_r last run (m), a contact point is known (0/1), where the last contact began (m),
  ///  in contact last run (0/1), started (0/1)]
  std::array<double, 5> state{};

  void reset() noexcept { state.fill(0.0); }
  /// The x_r to command this run for the x_r the law asks (`x_r`), at the measured `x`.
  double apply(double x_r, double x, bool in_contact) noexcept {
    if (state[4] == 0.0) state[0] = x;  // the reference sets out from where the wrist is
    double xr = x_r;
    if (in_contact) {
      if (state[3] == 0.0) {  // the contact begins here
        state[1] = 1.0;
        state[2] = x;
      }
    } else if (speed_m_s > 0.0) {
      const double ahead = direction * (x_r - state[0]);
      if (ahead > 0.0) xr = state[0] + direction * std::min(ahead, allowed_speed(state[0]) * period_s);
    }
    state[0] = xr;
    state[3] = in_contact ? 1.0 : 0.0;
    state[4] = 1.0;
    return xr;
  }
  /// The fastest x_r may move towards the surface from `at` (m/s).
  double allowed_speed(double at) const noexcept {
    if (state[1] == 0.0) return speed_m_s;
    const double d = direction * (state[2] - at) - zone_m;  // distance to the zone
    if (d <= 0.0 || decel_m_s2 <= 0.0) return d <= 0.0 ? speed_m_s : 1e300;
    return std::sqrt(speed_m_s * speed_m_s + 2.0 * decel_m_s2 * d);
  }
};

}  // namespace pneuma::impedance
