// Pneumatic muscle (McKibben) statics: Tondu–Lopez force and braid-geometry volume.
//
//   ε = 1 − L / L_n                      contraction (L_n: nominal, unpressurised length)
//   F = π r0² p_g [a (1 − k ε)² − b],    a = 3 / tan²α0,  b = 1 / sin²α0       (Tondu–Lopez)
//   k = (1 − √(b/a)) / ε_max             so that F = 0 at the maximum contraction ε_max
//   V = π r_v² L_n / sin²α0 · (1 − ε) [1 − (1 − ε)² cos²α0] + V_dead            (braid volume)
//
// DESIGN.md §5: r0 is a force calibration (5.7 mm gives ≈ 310 N at 5 bar gauge and ε = 0),
// r_v the radius used for the volume; the paper's "20 mm radius" would give kN at 5 bar.
// A muscle only pulls: F is clipped at 0 (slack beyond ε_max, or below atmosphere).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pneuma::model {

struct MuscleParams {
  double alpha0_rad = 28.0 * std::numbers::pi / 180.0;  ///< braid angle at rest (DESIGN §5)
  double eps_max = 0.21;                    ///< maximum contraction (paper §V)
  double r0_force_m = 5.7e-3;               ///< force-calibration radius (DESIGN §5)
  double r_volume_m = 10e-3;                ///< volume radius (paper's 20 mm read as a diameter)
  double dead_volume_m3 = 5e-6;             ///< fittings and tube to the valves
  double braid_friction = 0.3;              ///< dry braid friction as a fraction of π r0² p_g
};

/// Constants of one muscle, precomputed from its parameters and nominal length.
struct Muscle {
  double area_m2 = 0;    ///< π r0²
  double a = 0, b = 0, k = 0;
  double vol_scale_m3 = 0;  ///< π r_v² L_n / sin²α0
  double cos2 = 0;          ///< cos²α0
  double dead_m3 = 0;
  double nominal_length_m = 0, inv_nominal_length = 0;
  double friction = 0;

  static Muscle make(const MuscleParams& p, double nominal_length_m) {
    Muscle m;
    const double s = std::sin(p.alpha0_rad), t = std::tan(p.alpha0_rad), c = std::cos(p.alpha0_rad);
    m.area_m2 = std::numbers::pi * p.r0_force_m * p.r0_force_m;
    m.a = 3.0 / (t * t);
    m.b = 1.0 / (s * s);
    m.k = (1.0 - std::sqrt(m.b / m.a)) / p.eps_max;
    m.vol_scale_m3 = std::numbers::pi * p.r_volume_m * p.r_volume_m * nominal_length_m / (s * s);
    m.cos2 = c * c;
    m.dead_m3 = p.dead_volume_m3;
    m.nominal_length_m = nominal_length_m;
    m.inv_nominal_length = 1.0 / nominal_length_m;
    m.friction = p.braid_friction;
    return m;
  }

  double contraction(double length_m) const { return 1.0 - length_m / nominal_length_m; }

  /// Static pulling force [N] at contraction ε and gauge pressure p_g [Pa]; ≥ 0.
  double force(double eps, double p_gauge_pa) const {
    const double q = 1.0 - k * eps;
    return std::max(0.0, area_m2 * p_gauge_pa * (a * q * q - b));
  }

  /// Chamber volume [m³] at contraction ε (the braid part is clipped at 0 when over-stretched).
  double volume(double eps) const {
    const double x = 1.0 - eps;
    return vol_scale_m3 * std::max(0.0, x * (1.0 - x * x * cos2)) + dead_m3;
  }

  /// dV/dε [m³]: the rate used for the pressure change of a moving muscle.
  double dvolume_deps(double eps) const {
    const double x = 1.0 - eps;
    if (x * (1.0 - x * x * cos2) <= 0.0) return 0.0;
    return vol_scale_m3 * (3.0 * x * x * cos2 - 1.0);
  }
};

}  // namespace pneuma::model
