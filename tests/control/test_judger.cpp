// The contact judger (plugins/impedance/contact_judger.hpp): eq. 7's switch as printed
// (F ≠ 0) and the latched working reading with its two ways out.
#include <gtest/gtest.h>

#include "contact_judger.hpp"

namespace imp = pneuma::impedance;
using J = imp::ContactJudger;

TEST(ContactJudger, Eq7PaperFormIsFNotZero) {
  J paper(J::Mode::paper, 0.1, 0.05, 0, 1);
  EXPECT_FALSE(paper.step(0.0, 0.01, 0.01, 0.0));
  EXPECT_TRUE(paper.step(1e-9, 0.01, 0.01, 0.0));
  EXPECT_FALSE(paper.step(0.0, 0.02, 0.01, 0.009));  // on the surface at F = 0: releases
}

TEST(ContactJudger, WorkingHoldsAtEntryWhileThePlanLagsXAndXrRunsAhead) {
  J j(J::Mode::working, 0.1, 0.05, 0, 1);
  EXPECT_FALSE(j.step(0.05, 0.01000, 0.01008, 0.01000));  // below the 0.1 N threshold
  // Enters with the plan 80 µm behind the wrist (the inner loop's tracking error).
  EXPECT_TRUE(j.step(0.2, 0.01001, 0.01008, 0.01001));
  // F < F_r puts x_r = x − Δx' 0.3 mm ahead: neither this nor the lagging plan releases
  // (rules on x_p − x or on x_p − x_r alone would, and re-enter on the next tick).
  EXPECT_TRUE(j.step(0.5, 0.01002, 0.01008, 0.0104));
  EXPECT_TRUE(j.step(1.0, 0.01003, 0.01008, 0.0104));
}

TEST(ContactJudger, WorkingLeavesWhenThePlanIsBehindItsEntryAndTheEndEffectorEvenUnderForce) {
  J j(J::Mode::working, 0.1, 0.05, 0, 1);
  EXPECT_TRUE(j.step(3.0, 0.0100, 0.0100, 0.0100));   // enters: x_in = x_p,in = 10 mm
  EXPECT_TRUE(j.step(3.0, 0.0120, 0.0101, 0.0101));   // the plan goes deeper
  // A moving surface pushed the wrist back to 9.5 mm: the plan (9.8 mm) is behind its
  // entry point but still beyond the wrist, so it still asks for contact.
  EXPECT_TRUE(j.step(3.0, 0.0098, 0.0095, 0.0095));
  EXPECT_FALSE(j.step(3.0, 0.0094, 0.0095, 0.0095));  // behind both: leaves, even at 3 N
}

TEST(ContactJudger, WorkingDoesNotReenterWhileThePlanRetreats) {
  J j(J::Mode::working, 0.1, 0.05, 0, 1);
  EXPECT_TRUE(j.step(3.0, 0.0100, 0.0100, 0.0100));
  EXPECT_TRUE(j.step(3.0, 0.0101, 0.0100, 0.0100));
  EXPECT_FALSE(j.step(3.0, 0.0099, 0.0100, 0.0100));   // leaves
  EXPECT_FALSE(j.step(2.8, 0.0098, 0.0100, 0.0098));   // still pressed, the plan retreats: out
  EXPECT_FALSE(j.step(1.0, 0.0097, 0.00995, 0.0097));
  EXPECT_TRUE(j.step(0.5, 0.0098, 0.00990, 0.0098));   // the plan advances again: enters
}

TEST(ContactJudger, WorkingLeavesWhenNothingIsFeltAndXrFellBehindTheEntryPoint) {
  // F_r = 0: x_r = x − Δx' follows the wrist when it falls away from the surface.
  J j(J::Mode::working, 0.2, 0.1, 1e-4, 1);
  EXPECT_TRUE(j.step(0.3, 0.0100, 0.0100, 0.0100));     // enters at x_in = 10 mm
  EXPECT_TRUE(j.step(0.0, 0.0120, 0.0099, 0.00995));    // nothing felt, x_r 50 µm behind: margin
  EXPECT_TRUE(j.step(0.15, 0.0120, 0.0098, 0.0098));    // x_r 0.2 mm behind, but F above release
  EXPECT_FALSE(j.step(0.05, 0.0120, 0.0098, 0.0098));   // nothing felt and behind: leaves
  EXPECT_FALSE(j.step(0.15, 0.0120, 0.0098, 0.0120));   // out: F below enter does not re-enter
  EXPECT_TRUE(j.step(0.25, 0.0120, 0.0101, 0.0120));    // touches again: a new entry point
  EXPECT_TRUE(j.step(0.0, 0.0120, 0.01005, 0.01005));   // 50 µm behind the new one: stays
}

TEST(ContactJudger, WorkingMarginAndNegativeDirection) {
  J j(J::Mode::working, 0.1, 0.05, 1e-4, -1);
  EXPECT_TRUE(j.step(1.0, -0.0100, -0.0100, -0.0100));
  EXPECT_TRUE(j.step(1.0, -0.00995, -0.0100, -0.0100));  // 50 µm behind along d = −1: margin
  EXPECT_FALSE(j.step(1.0, -0.0098, -0.0100, -0.0100));  // 200 µm behind
}
