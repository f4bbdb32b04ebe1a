// Eq. (2) and (27): the environment's force law of pneuma/model/environment_law.hpp, the
// one the plant simulates and identification fits (DESIGN §4.9: mm, N; unilateral).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pneuma/model/environment_law.hpp"

namespace model = pneuma::model;

TEST(Eq2, LinearEnvironmentIsSpringDamperMass) {
  // K_e = 10 N/mm, C_e = 0.05 N·s/mm, M_e = 0.2 kg; 2 mm deep, 10 mm/s, 0.5 m/s².
  const model::EnvironmentLaw law{.k_linear = 1e4, .damping = 50, .mass = 0.2};
  EXPECT_DOUBLE_EQ(law.force(2e-3, 0.01, 0.5), 20 + 0.5 + 0.1);
  EXPECT_DOUBLE_EQ(law.contact_force(2e-3, 0.01, 0.5), 20.6);
}

TEST(Eq2, ContactIsUnilateral) {
  const model::EnvironmentLaw law{.k_linear = 1e4, .damping = 50};
  EXPECT_EQ(law.contact_force(-1e-3, 0.0, 0.0), 0.0);   // not touching
  EXPECT_EQ(law.contact_force(0.0, 1.0, 0.0), 0.0);     // at the surface
  EXPECT_EQ(law.contact_force(1e-4, -0.1, 0.0), 0.0);   // 1 N of spring, −5 N of damping: never pulls
  EXPECT_DOUBLE_EQ(law.force(1e-4, -0.1, 0.0), -4.0);   // the bilateral law does
}

TEST(Eq27, CubicStiffnessVariesAsFifteenSinPiTOverTenPlusFifteen) {
  // K_e(t) = 15 sin(πt/10) + 15 N/mm³ (DESIGN §4.9): K_cub = 15 N/mm³, K(t) = 1 + sin(πt/10).
  const model::EnvironmentLaw law{.k_cubic = 15e9};
  const model::StiffnessModulation k{.amplitude = 1.0, .omega_rad_s = std::numbers::pi / 10, .floor = 0.02};
  const double d = 2e-3;  // 2 mm: Δx³ = 8 mm³
  for (double t : {0.0, 2.0, 5.0, 7.5, 12.0}) {
    const double ke_n_mm3 = 15 * std::sin(std::numbers::pi * t / 10) + 15;
    EXPECT_NEAR(law.with_stiffness_factor(k.factor(t)).force(d, 0, 0), ke_n_mm3 * 8, 1e-9) << "t=" << t;
  }
  // It reaches 0 at t = 15 s: clipped at the floor (2 % of 15 N/mm³).
  EXPECT_NEAR(law.with_stiffness_factor(k.factor(15.0)).force(d, 0, 0), 0.02 * 15 * 8, 1e-9);
  EXPECT_EQ(model::StiffnessModulation{}.factor(15.0), 1.0);  // no modulation: K(t) = 1
}

TEST(Eq27, RegressorAndLocalStiffnessAreTheLawsDerivatives) {
  const model::EnvironmentLaw law{.k_linear = 3e3, .k_cubic = 15e9, .damping = 20, .mass = 0.1};
  const double d = 1.5e-3, v = 0.02, a = -0.3;
  const auto g = model::EnvironmentLaw::regressor(d, v, a);
  EXPECT_DOUBLE_EQ(g[0] * law.k_linear + g[1] * law.k_cubic + g[2] * law.damping + g[3] * law.mass,
                   law.force(d, v, a));
  const double h = 1e-9;
  EXPECT_NEAR(law.local_stiffness(d), (law.force(d + h, v, a) - law.force(d - h, v, a)) / (2 * h), 1e-3);
  EXPECT_DOUBLE_EQ(law.local_stiffness(d), 3e3 + 3 * 15e9 * d * d);
}
