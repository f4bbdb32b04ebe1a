// The reference of a position-based impedance controller (eq. 7) and the settings that
// the conventional and the Hammerstein controllers share.
//
//   in contact:  x_r = x − d·Δx'    (law: measured; eq. 7 as printed, DESIGN.md §4.1:
//                                    with the inner loop tracking x_r, an integral force law)
//                x_r = x_p − d·Δx'  (law: planned; classic position-based impedance)
//   otherwise:   x_r = x_p
// d = ±1 is the direction along the contact axis in which pushing raises F (the force is
// a magnitude, F ≥ 0, so Δx' > 0 when F > F_r must move x_r away from the environment).
// Lengths in m here; the controllers scale to their internal length unit.
#pragma once

namespace pneuma::impedance {

enum class Mode { working, paper };
enum class ReferenceLaw { measured, planned };

struct ImpedanceSettings {
  Mode mode = Mode::working;
  ReferenceLaw law = ReferenceLaw::measured;
  double direction = 1.0;     ///< d, +1 or −1
  double length_scale = 1.0;  ///< internal length per metre: 1 (m) or 1000 (mm)
};

inline double reference(const ImpedanceSettings& s, bool contact, double x_p, double x,
                        double dx_m) noexcept {
  if (!contact) return x_p;
  return (s.law == ReferenceLaw::measured ? x : x_p) - s.direction * dx_m;
}

}  // namespace pneuma::impedance
