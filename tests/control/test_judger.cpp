// The contact judger (plugins/impedance/contact_judger.hpp): eq. 7's switch as printed
// (F ≠ 0) and the latched working reading with its two ways out.
#include <gtest/gtest.h>

#include "impedance/contact_judger.hpp"

namespace imp = pneuma::impedance;
using J = imp::ContactJudger;

TEST(ContactJudger, Eq7PaperFormIsFNotZero) {
  J paper(J::Mode::paper, 0.1, 0.05, 0, 1e-3, 1, 1);
  EXPECT_FALSE(paper.step(0.0, 0.01, 0.01, 0.0));
  EXPECT_TRUE(paper.step(1e-9, 0.01, 0.01, 0.0));
  EXPECT_FALSE(paper.step(0.0, 0.02, 0.01, 0.009));  // on the surface at F = 0: releases
}

TEST(ContactJudger, WorkingHoldsAtEntryWhileThePlanLagsXAndXrRunsAhead) {
  J j(J::Mode::working, 0.1, 0.05, 0, 1e-3, 1, 1);
  EXPECT_FALSE(j.step(0.05, 0.01000, 0.01008, 0.01000));  // below the 0.1 N threshold
  // Enters with the plan 80 µm behind the wrist (the inner loop's tracking error).
  EXPECT_TRUE(j.step(0.2, 0.01001, 0.01008, 0.01001));
  // F < F_r puts x_r = x − Δx' 0.3 mm ahead: neither this nor the lagging plan releases
  // (rules on x_p − x or on x_p − x_r alone would, and re-enter on the next tick).
  EXPECT_TRUE(j.step(0.5, 0.01002, 0.01008, 0.0104));
  EXPECT_TRUE(j.step(1.0, 0.01003, 0.01008, 0.0104));
}

TEST(ContactJudger, WorkingLeavesWhenThePlanIsBehindItsEntryAndTheEndEffectorEvenUnderForce) {
  J j(J::Mode::working, 0.1, 0.05, 0, 1e-3, 1, 1);
  EXPECT_TRUE(j.step(3.0, 0.0100, 0.0100, 0.0100));   // enters: x_in = x_p,in = 10 mm
  EXPECT_TRUE(j.step(3.0, 0.0120, 0.0101, 0.0101));   // the plan goes deeper
  // A moving surface pushed the wrist back to 9.5 mm: the plan (9.8 mm) is behind its
  // entry point but still beyond the wrist, so it still asks for contact.
  EXPECT_TRUE(j.step(3.0, 0.0098, 0.0095, 0.0095));
  EXPECT_FALSE(j.step(3.0, 0.0094, 0.0095, 0.0095));  // behind both: leaves, even at 3 N
}

TEST(ContactJudger, WorkingDoesNotReenterWhileThePlanRetreats) {
  J j(J::Mode::working, 0.1, 0.05, 0, 1e-3, 1, 1);
  EXPECT_TRUE(j.step(3.0, 0.0100, 0.0100, 0.0100));
  EXPECT_TRUE(j.step(3.0, 0.0101, 0.0100, 0.0100));
  EXPECT_FALSE(j.step(3.0, 0.0099, 0.0100, 0.0100));   // leaves
  EXPECT_FALSE(j.step(2.8, 0.0098, 0.0100, 0.0098));   // still pressed, the plan retreats: out
  EXPECT_FALSE(j.step(1.0, 0.0097, 0.00995, 0.0097));
  EXPECT_TRUE(j.step(0.5, 0.0098, 0.00990, 0.0098));   // the plan advances again: enters
}

TEST(ContactJudger, WorkingEntersWhenTheWristRunsIntoASurfaceAheadOfARetreatingPlan) {
  // Out of contact with the plan retreating but still 10 mm beyond the wrist (a moving
  // surface that was soft a moment ago): a force means the surface is there; position
  // control towards the plan would drive into it.
  J j(J::Mode::working, 0.2, 0.05, 0, 1e-3, 1, 1);
  EXPECT_FALSE(j.step(0.0, 0.0300, 0.0200, 0.0300));
  EXPECT_TRUE(j.step(0.5, 0.0299, 0.0201, 0.0299));
}

TEST(ContactJudger, WorkingLeavesWhenNothingIsFeltAndXrFellBehindWhereTheSurfaceWasLastFelt) {
  // F_r = 0: x_r = x − Δx' follows the wrist when it falls away from the surface.
  J j(J::Mode::working, 0.2, 0.1, 0, 1e-4, 1, 1);
  EXPECT_TRUE(j.step(0.3, 0.0100, 0.0100, 0.0100));     // enters at 10 mm
  EXPECT_TRUE(j.step(0.0, 0.0120, 0.0099, 0.00995));    // nothing felt, x_r 50 µm behind: margin
  EXPECT_TRUE(j.step(0.0, 0.0120, 0.0099, 0.0099));     // 0.1 mm: still within
  EXPECT_FALSE(j.step(0.0, 0.0120, 0.0098, 0.0098));    // 0.2 mm behind, nothing felt: leaves
  EXPECT_FALSE(j.step(0.15, 0.0120, 0.0098, 0.0120));   // out: F below enter does not re-enter
  EXPECT_TRUE(j.step(0.25, 0.0120, 0.0101, 0.0120));    // touches again
  EXPECT_TRUE(j.step(0.0, 0.0120, 0.01005, 0.01005));   // 50 µm behind the new point: stays
}

TEST(ContactJudger, WorkingHoldsABouncedWristThatTheImpedanceLeadsBack) {
  // After an impact (F_r > 0) the wrist bounces 3 mm off; the impedance first pulls x_r
  // back, then leads the wrist back to the surface (x_r(k−1) ahead of x(k−1)): no release.
  J j(J::Mode::working, 0.2, 0.1, 0, 1e-3, 3, 1);
  EXPECT_TRUE(j.step(20.0, 0.0300, 0.0100, 0.0100));  // enters; x_r(0) = 5 mm (pulled back)
  EXPECT_TRUE(j.step(0.0, 0.0300, 0.0070, 0.0050));   // off the surface: seems gone (1)
  EXPECT_TRUE(j.step(0.0, 0.0300, 0.0070, 0.0060));   // (2)
  EXPECT_TRUE(j.step(0.0, 0.0300, 0.0071, 0.0073));   // x_r(2) = 7.3 mm leads x(2) = 7 mm
  EXPECT_TRUE(j.step(0.0, 0.0300, 0.0073, 0.0074));
  EXPECT_TRUE(j.step(0.0, 0.0300, 0.0073, 0.0073));   // level: seems gone again (1)
  EXPECT_TRUE(j.step(0.0, 0.0300, 0.0073, 0.0073));   // (2)
  EXPECT_FALSE(j.step(0.0, 0.0300, 0.0073, 0.0073));  // (3): the impedance gave up leading
}

TEST(ContactJudger, WorkingFollowsASurfaceThatPushesTheWristBackAndIsFeltOnlyFaintly) {
  // A moving surface pushes the wrist back by 3 mm while F stays just above release (a
  // soft, cubic contact): the last-felt point moves with it, so a faint dip is no release.
  J j(J::Mode::working, 0.2, 0.1, 0, 1e-3, 1, 1);
  EXPECT_TRUE(j.step(0.3, 0.0300, 0.0100, 0.0100));
  for (int k = 1; k <= 30; ++k) EXPECT_TRUE(j.step(0.12, 0.0300, 0.0100 - 1e-4 * k, 0.0100 - 1e-4 * k)) << k;
  EXPECT_TRUE(j.step(0.05, 0.0300, 0.0070, 0.0070));    // a dip below release, on the surface
  EXPECT_FALSE(j.step(0.0, 0.0300, 0.0058, 0.0058));    // 1.2 mm off where it was last felt
}

TEST(ContactJudger, WorkingHoldsAWristThatSettlesAtZeroForceOnTheSurface) {
  // F_r = 0: the force loop backs off to F = 0 just behind the entry point (the penetration
  // at the entry force); within the release margin that is still the surface.
  J j(J::Mode::working, 0.2, 0.1, 0, 1e-3, 1, 1);
  EXPECT_TRUE(j.step(0.25, 0.0100, 0.0100, 0.0100));
  EXPECT_TRUE(j.step(0.0, 0.0110, 0.00998, 0.00998));  // 20 µm behind the entry point, F = 0
  EXPECT_TRUE(j.step(0.0, 0.0120, 0.00950, 0.00950));  // 0.5 mm: still within 1 mm
  EXPECT_FALSE(j.step(0.0, 0.0120, 0.00890, 0.00890)); // 1.1 mm: the surface is gone
}

TEST(ContactJudger, WorkingMarginAndNegativeDirection) {
  J j(J::Mode::working, 0.1, 0.05, 1e-4, 1e-3, 1, -1);
  EXPECT_TRUE(j.step(1.0, -0.0100, -0.0100, -0.0100));
  EXPECT_TRUE(j.step(1.0, -0.00995, -0.0100, -0.0100));  // 50 µm behind along d = −1: margin
  EXPECT_FALSE(j.step(1.0, -0.0098, -0.0100, -0.0100));  // 200 µm behind
}
