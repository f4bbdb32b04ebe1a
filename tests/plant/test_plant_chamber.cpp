// Chamber pressure dynamics through the full plant integrator with the joint locked
// (a blocked, isochoric chamber), against closed-form integrals of ṗ = (nRT/V) ṁ(p).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "plant_test_params.hpp"
#include "pneuma/random.hpp"

using namespace pneuma::plant;
using namespace pneuma::plant::test;

namespace {

/// Substeps until chamber 0 crosses p_target (rising or falling), after the command.
double time_to(WristModel& w, const WristModel::Valves& cmd, double p_target, bool rising) {
  for (int n = 1; n < 200000; ++n) {
    w.advance(cmd, 1);
    const double p = w.state()[4];
    if (rising ? p >= p_target : p <= p_target) return n * w.substep_s();
  }
  return -1.0;
}

}  // namespace

TEST(PlantChamber, BlockedChamberFillTo90PercentMatchesIso6358Integral) {
  // Choked while r = p/p_s ≤ b, then φ(r) = √(1 − ((r − b)/(1 − b))²):
  //   t90 = V / (n R T C ρ0) · [(b − r_atm) + (1 − b) asin((r90 − b)/(1 − b))]
  // V = V(ε = 0.1) = 9.4299e-5 m³, n = 1.3: t90 = 0.48497 s · 0.843724 = 0.4092 s,
  // plus the 10 ms opening delay of the valve.
  const WristParams p = locked();
  WristModel w;
  w.configure(p, no_environment(), kSubstep, 1);
  const double ps = p.gas.supply_abs(), pa = p.gas.atmosphere_pa, b = p.inlet.critical_ratio;
  const double v = w.muscle(0).volume(p.geometry.precontraction);
  const double r0 = pa / ps, r90 = (pa + 0.9 * (ps - pa)) / ps;
  const double t90 = v / (p.gas.n_fill * kGasConstant * p.gas.temperature_k * p.inlet.conductance * kRho0) *
                     ((b - r0) + (1.0 - b) * std::asin((r90 - b) / (1.0 - b)));
  EXPECT_NEAR(t90, 0.4092, 5e-4);
  const double t = time_to(w, {true, false, false, false, false, false, false, false}, pa + 0.9 * (ps - pa), true);
  std::printf("[ report ] blocked-chamber fill to 90%%: %.4f s after the valve opens (+ %.0f ms delay); "
              "closed form %.4f s; V = %.1f cm^3\n",
              t - p.delay_open_s, p.delay_open_s * 1e3, t90, v * 1e6);
  EXPECT_NEAR(t - p.delay_open_s, t90, 2.0 * kSubstep + 1e-3 * t90);
}

TEST(PlantChamber, BlockedChamberExhaustTo10PercentMatchesIso6358Integral) {
  // From supply, choked while p_atm/p ≤ b: t1 = V/(n R T C ρ0) ln(p_s b / p_atm); then
  // with r = p_atm/p: dt = V/(n R T C ρ0) dr / (r φ(r)) from r = b to p_atm/p_10.
  WristParams p = locked();
  p.p0_pa[0] = p.gas.supply_abs();
  WristModel w;
  w.configure(p, no_environment(), kSubstep, 1);
  const double ps = p.gas.supply_abs(), pa = p.gas.atmosphere_pa, b = p.exhaust.critical_ratio;
  const double v = w.muscle(0).volume(p.geometry.precontraction);
  const double scale = v / (p.gas.n_exhaust * kGasConstant * p.gas.temperature_k * p.exhaust.conductance * kRho0);
  const double p10 = pa + 0.1 * (ps - pa), r_end = pa / p10;
  const int n = 20000;  // Simpson on [b, r_end]
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = b + (r_end - b) * i / n;
    const double x = (r - b) / (1.0 - b);
    const double f = 1.0 / (r * std::sqrt(1.0 - x * x));
    sum += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  const double t10 = scale * (std::log(ps * b / pa) + sum * (r_end - b) / (3.0 * n));
  const double t = time_to(w, {false, true, false, false, false, false, false, false}, p10, false);
  std::printf("[ report ] blocked-chamber exhaust to 10%%: %.4f s after the valve opens; closed form %.4f s\n",
              t - p.delay_open_s, t10);
  EXPECT_NEAR(t - p.delay_open_s, t10, 2.0 * kSubstep + 1e-3 * t10);
}

TEST(PlantChamber, PressureStaysBetweenAtmosphereAndSupplyUnderRandomValves) {
  const WristParams p = locked();
  WristModel w;
  w.configure(p, no_environment(), kSubstep, 1);
  pneuma::Rng rng(42);
  WristModel::Valves cmd{};
  double lo = 1e9, hi = 0.0;
  int hold = 0;
  for (int tick = 0; tick < 20000; ++tick) {  // 20 s of random valve patterns held 1–800 ms
    if (--hold <= 0) {
      for (auto& c : cmd) c = rng.uniform() < 0.5;
      hold = 1 + static_cast<int>(800 * rng.uniform());
    }
    w.advance(cmd, 10);
    for (int i = 0; i < 4; ++i) {
      lo = std::min(lo, w.state()[4 + i]);
      hi = std::max(hi, w.state()[4 + i]);
    }
  }
  EXPECT_GE(lo, p.gas.atmosphere_pa - 1e-3);
  EXPECT_LE(hi, p.gas.supply_abs() + 1e-3);
  EXPECT_GT(hi, p.gas.supply_abs() - 0.2e5) << "the random pattern should come near the supply";
  EXPECT_LT(lo, p.gas.atmosphere_pa + 0.2e5) << "and near atmosphere";
}

TEST(PlantChamber, InletAndExhaustOpenSettleBetweenAtmosphereAndSupply) {
  // Equal valves, steady state: C ρ0 p_s φ(p/p_s) = C ρ0 p φ(p_atm/p) → a single p in between.
  const WristParams p = locked();
  WristModel w;
  w.configure(p, no_environment(), kSubstep, 1);
  w.advance({true, true, false, false, false, false, false, false}, 50000);
  const double pm = w.state()[4];
  const ValveFlow& f = w.chamber().inlet;
  EXPECT_NEAR(f.mass_flow(p.gas.supply_abs(), pm), f.mass_flow(pm, p.gas.atmosphere_pa), 1e-9);
  EXPECT_GT(pm, p.gas.atmosphere_pa + 1e5);
  EXPECT_LT(pm, p.gas.supply_abs() - 1e5);
}
