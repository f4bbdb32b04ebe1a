// The guarded approach (impedance/approach_guard.hpp): how fast x_r may move towards a
// surface, before any contact and after one.
#include <gtest/gtest.h>

#include <cmath>

#include "impedance/approach_guard.hpp"

namespace imp = pneuma::impedance;

namespace {

constexpr double kT = 1e-3;

imp::ApproachGuard guard(double direction = 1.0) {
  imp::ApproachGuard g;
  g.speed_m_s = 0.02;
  g.zone_m = 0.005;
  g.decel_m_s2 = 1.0;
  g.period_s = kT;
  g.direction = direction;
  return g;
}

}  // namespace

TEST(ApproachGuard, BeforeAnyContactAStepTowardsTheSurfaceIsWalkedAtTheApproachSpeed) {
  for (double d : {1.0, -1.0}) {
    imp::ApproachGuard g = guard(d);
    double xr = g.apply(0.0, 0.0, false);
    EXPECT_EQ(xr, 0.0);
    for (int k = 1; k <= 100; ++k) {
      xr = g.apply(d * 0.03, 0.0, false);
      EXPECT_NEAR(xr, d * 0.02 * k * kT, 1e-12) << k;  // 20 µm per 1 ms tick
    }
  }
}

TEST(ApproachGuard, TheReferenceSetsOutFromTheMeasuredPosition) {
  imp::ApproachGuard g = guard();
  EXPECT_NEAR(g.apply(0.03, 0.01, false), 0.01 + 0.02 * kT, 1e-12);
}

TEST(ApproachGuard, AwayFromTheSurfaceAndInContactTheReferencePasses) {
  imp::ApproachGuard g = guard();
  g.apply(0.0, 0.0, false);
  EXPECT_EQ(g.apply(-0.03, 0.0, false), -0.03);  // moving away
  EXPECT_EQ(g.apply(0.05, 0.0, true), 0.05);     // in contact: eq. 7's x_r as it is
  imp::ApproachGuard off = guard();
  off.speed_m_s = 0.0;
  off.apply(0.0, 0.0, false);
  EXPECT_EQ(off.apply(0.03, 0.0, false), 0.03);
}

TEST(ApproachGuard, ASlowReferenceIsNotChanged) {
  imp::ApproachGuard g = guard();
  for (int k = 0; k < 500; ++k) {
    const double x = 0.015 * k * kT;  // 15 mm/s, the wrist on it
    EXPECT_EQ(g.apply(x, x, false), x) << k;
  }
}

TEST(ApproachGuard, AfterAContactOnlyTheZoneBeforeWhereItBeganIsSlow) {
  imp::ApproachGuard g = guard();
  g.apply(0.0, 0.0, false);
  g.apply(0.02, 0.02, true);  // a contact begins at 20 mm
  g.apply(0.0, 0.0, false);   // released, back at 0 at once
  // 15 mm before the zone: at most √(v² + 2 a d) = √(0.02² + 2 · 1 · 0.015) = 0.1744 m/s
  const double allowed = std::sqrt(0.02 * 0.02 + 2.0 * 1.0 * 0.015);
  EXPECT_NEAR(g.allowed_speed(0.0), allowed, 1e-12);
  EXPECT_NEAR(g.apply(0.03, 0.0, false), allowed * kT, 1e-12);
  EXPECT_NEAR(g.allowed_speed(0.016), 0.02, 1e-12);  // inside the 5 mm zone
  EXPECT_NEAR(g.allowed_speed(0.025), 0.02, 1e-12);  // and past where the contact began
  // the speed falls as the reference runs towards the zone
  double xr = 0.0, v_prev = 1e9;
  for (int k = 0; k < 400 && xr < 0.015; ++k) {
    const double before = xr;
    xr = g.apply(0.03, xr, false);
    const double v = (xr - before) / kT;
    EXPECT_LE(v, v_prev + 1e-9);
    v_prev = v;
  }
  EXPECT_LT(v_prev, 0.03);
}

TEST(ApproachGuard, ANewContactMovesTheZone) {
  imp::ApproachGuard g = guard();
  g.apply(0.0, 0.0, false);
  g.apply(0.02, 0.02, true);
  g.apply(0.02, 0.02, true);  // still the same contact: its start stays
  g.apply(0.0, 0.0, false);
  g.apply(0.01, 0.01, true);  // a new one at 10 mm
  g.apply(0.0, 0.0, false);
  EXPECT_NEAR(g.allowed_speed(0.006), 0.02, 1e-12);  // within 5 mm of 10 mm
  EXPECT_GT(g.allowed_speed(0.004), 0.02);
}
