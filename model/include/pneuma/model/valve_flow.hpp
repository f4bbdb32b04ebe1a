// ISO 6358 mass flow through a valve, and the constants of the gas.
//
//   ṁ = C ρ0 p_up √(T0 / T_up) φ(r),   r = p_down / p_up
//   φ = 1                                  r ≤ b        (choked)
//   φ = √(1 − ((r − b) / (1 − b))²)        b < r < r_l  (sub-sonic)
//   φ = φ(r_l) (1 − r) / (1 − r_l)         r ≥ r_l      (laminar end, r_l = 0.999)
//
// The laminar end (as in ISO 6358-3 and Simscape's pneumatic valves) keeps dṁ/dp finite
// near r = 1: the √ law alone is not Lipschitz there and an explicit integrator would
// overshoot the supply pressure. Reference conditions (ANR, ISO 8778): T0 = 293.15 K,
// ρ0 = 1.185 kg/m³. Flow reverses when p_down > p_up.
#pragma once

#include <cmath>

namespace pneuma::model {

inline constexpr double kGasConstant = 287.05;  ///< J/(kg·K), dry air
inline constexpr double kRho0 = 1.185;          ///< kg/m³ at ANR reference conditions
inline constexpr double kT0 = 293.15;           ///< K, ANR reference temperature
inline constexpr double kLaminarRatio = 0.999;

struct ValveFlowParams {
  double conductance = 1.5e-9;  ///< C [m³/(s·Pa)]; 0.15 dm³/(s·bar) (DESIGN §5)
  double critical_ratio = 0.35; ///< b (DESIGN §5)
};

/// Precomputed constants of one valve type at one gas temperature.
struct ValveFlow {
  double c_rho = 0;      ///< C ρ0 √(T0/T) [kg/(s·Pa)]
  double b = 0;
  double inv_1mb = 0;    ///< 1 / (1 − b)
  double lam_slope = 0;  ///< φ(r_l) / (1 − r_l)

  static ValveFlow make(const ValveFlowParams& p, double temperature_k) {
    ValveFlow v;
    v.c_rho = p.conductance * kRho0 * std::sqrt(kT0 / temperature_k);
    v.b = p.critical_ratio;
    v.inv_1mb = 1.0 / (1.0 - p.critical_ratio);
    const double x = (kLaminarRatio - v.b) * v.inv_1mb;
    v.lam_slope = std::sqrt(1.0 - x * x) / (1.0 - kLaminarRatio);
    return v;
  }

  /// φ(r) for 0 ≤ r ≤ 1.
  double phi(double r) const {
    if (r <= b) return 1.0;
    if (r >= kLaminarRatio) return lam_slope * (1.0 - r);
    const double x = (r - b) * inv_1mb;
    return std::sqrt(1.0 - x * x);
  }

  /// Mass flow [kg/s] from the port at p1 to the port at p2 (negative if p2 > p1).
  /// Written without the ratio's division: p_up φ(r) = √(p_up² − ((p_dn − b p_up)/(1 − b))²).
  double mass_flow(double p1_pa, double p2_pa) const {
    if (p1_pa >= p2_pa) return c_rho * up_phi(p1_pa, p2_pa);
    return -c_rho * up_phi(p2_pa, p1_pa);
  }

 private:
  /// p_up · φ(p_dn / p_up) for p_dn ≤ p_up.
  double up_phi(double up, double dn) const {
    if (dn <= b * up) return up;
    if (dn >= kLaminarRatio * up) return lam_slope * (up - dn);
    const double x = (dn - b * up) * inv_1mb;
    return std::sqrt(up * up - x * x);
  }
};

}  // namespace pneuma::model
