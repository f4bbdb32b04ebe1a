// Eq. (3)–(8): the conventional and the Hammerstein impedance controllers as models.
#include <gtest/gtest.h>

#include <cmath>

#include "impedance/conventional_impedance.hpp"
#include "impedance/hammerstein_impedance.hpp"

namespace imp = pneuma::impedance;

namespace {
struct Sample {
  double x_p, x, f, f_r;
  bool contact;
};
Sample input(int k) {
  const double t = k * 1e-3;
  return {0.01 * std::sin(3 * t), 0.009 * std::sin(3 * t + 0.1), 4 + 3 * std::sin(7 * t) + 0.5 * std::cos(40 * t),
          3.0, (k > 100 && k < 700) || k > 900};
}

void expect_equivalent(imp::Mode mode, double conv_scale, double ha_scale, double tol) {
  // K', C', M' = K_d, C_d, M_d, all positive (SI: 10 N/mm, 0.06 N·s/mm, 1e-4 N·s²/mm).
  const double k = 1e4, c = 60, m = 0.1, T = 1e-3;
  imp::ConventionalImpedance conv({.mode = mode, .direction = -1, .length_scale = conv_scale}, {m, c, k}, T);
  imp::HammersteinSettings hs;
  hs.base = {.mode = mode, .direction = -1, .length_scale = ha_scale};
  hs.gamma_scale = 0.0;  // adaptation off (mode paper and working)
  hs.law.rates = imp::Vector4::Zero();  // (mode working)
  imp::HammersteinImpedance ha(hs, {m, c, k}, T);
  for (int i = 0; i < 1500; ++i) {
    const Sample s = input(i);
    const auto a = conv.step(s.x_p, s.x, s.f, s.f_r, s.contact);
    const auto b = ha.step(s.x_p, s.x, s.f, s.f_r, s.contact);
    if (tol == 0) {
      ASSERT_EQ(a.x_r, b.x_r) << "tick " << i;
      ASSERT_EQ(a.dx, b.dx) << "tick " << i;
    } else {
      ASSERT_NEAR(a.x_r, b.x_r, tol) << "tick " << i;
    }
  }
  EXPECT_EQ(ha.alpha(), imp::Vector4(0, 0, 1, 0));
}
}  // namespace

TEST(Eq8, HammersteinWithGammaZeroEqualsConventionalSampleForSample) {
  expect_equivalent(imp::Mode::working, 1.0, 1.0, 0.0);
  expect_equivalent(imp::Mode::paper, 1.0, 1.0, 0.0);
  expect_equivalent(imp::Mode::working, 1000.0, 1000.0, 0.0);
}

TEST(Eq8, HammersteinInMillimetresEqualsConventionalInMetres) {
  expect_equivalent(imp::Mode::working, 1.0, 1000.0, 1e-15);
  expect_equivalent(imp::Mode::paper, 1.0, 1000.0, 1e-15);
}

TEST(Eq7, MeasuredLawIsAnIntegralForceLawThatReachesFr) {
  // Static element K_d = 10 N/mm, environment K_e = 10 N/mm at x_e = 1 mm, ideal one-tick
  // servo x(k+1) = x_r(k), plan 5 mm deep: x_r = x − (F − F_r)/K_d lands on F = F_r.
  const double kd = 1e4, ke = 1e4, xe = 1e-3, xp = 6e-3, fr = 3;
  imp::ConventionalImpedance conv({.direction = 1}, {0, 0, kd}, 1e-3);
  double x = xe;
  for (int i = 0; i < 5; ++i) x = conv.step(xp, x, ke * std::max(0.0, x - xe), fr, true).x_r;
  EXPECT_NEAR(ke * (x - xe), fr, 1e-9);
}

TEST(Eq7, PlannedLawLeavesAForceErrorProportionalToThePlanDepth) {
  // x_r = x_p − (F − F_r)/K_d, K_e = K_d/2: F = K_e (x_p − x_e + F_r/K_d) / (1 + K_e/K_d)
  // = 5000 · 5.3 mm / 1.5 = 17.67 N for F_r = 3 N.
  const double kd = 1e4, ke = 5e3, xe = 1e-3, xp = 6e-3, fr = 3;
  imp::ConventionalImpedance conv({.law = imp::ReferenceLaw::planned, .direction = 1}, {0, 0, kd}, 1e-3);
  double x = xe;
  for (int i = 0; i < 200; ++i) x = conv.step(xp, x, ke * std::max(0.0, x - xe), fr, true).x_r;
  EXPECT_NEAR(ke * (x - xe), ke * (xp - xe + fr / kd) / 1.5, 1e-6);
}

TEST(Eq7, FreeSpaceFollowsThePlanAndDirectionSetsTheSign) {
  imp::ConventionalImpedance pos({.direction = 1}, {0, 0, 1e4}, 1e-3);
  imp::ConventionalImpedance neg({.direction = -1}, {0, 0, 1e4}, 1e-3);
  EXPECT_EQ(pos.step(0.02, 0.01, 5, 0, false).x_r, 0.02);
  EXPECT_DOUBLE_EQ(pos.step(0.02, 0.01, 5, 0, true).x_r, 0.01 - 5e-4);  // backs off along +
  EXPECT_DOUBLE_EQ(neg.step(0.02, 0.01, 5, 0, true).x_r, 0.01 + 5e-4);
}

TEST(Eq7, WorkingModeRestartsTheElementAtEachContactPaperModeDoesNot) {
  const double k = 1e4, c = 60, m = 0.1;
  imp::ConventionalImpedance w({.mode = imp::Mode::working}, {m, c, k}, 1e-3);
  imp::ConventionalImpedance p({.mode = imp::Mode::paper}, {m, c, k}, 1e-3);
  for (int i = 0; i < 50; ++i) {
    w.step(0, 0, 0, 3, false);
    p.step(0, 0, 0, 3, false);  // F_e = −3 N integrates in the paper form
  }
  EXPECT_EQ(w.element().state().norm(), 0.0);
  EXPECT_GT(p.element().state().norm(), 0.0);
  // From rest: the paper's output at the start of the hold interval has no feedthrough; the
  // working one, at its end, answers within the tick (C Bd F_e: 2 N over 1 ms of the element).
  imp::ConventionalImpedance w2({.mode = imp::Mode::working}, {m, c, k}, 1e-3);
  imp::ConventionalImpedance p2({.mode = imp::Mode::paper}, {m, c, k}, 1e-3);
  const double dx = w2.step(0, 0, 5, 3, true).dx;
  EXPECT_NEAR(dx, w2.element().state()[1] / m, 1e-18);
  EXPECT_GT(dx, 0.0);
  EXPECT_EQ(p2.step(0, 0, 5, 3, true).dx, 0.0);
}

TEST(Eq8, FastWorkingElementIsTheStaticConventionalElementWithinTheTick) {
  // K' = 10 N/mm, C' = 0.005 N·s/mm, M' = 6.25e-7 N·s²/mm (ω_n = 4000 rad/s, ζ = 1), α = α0:
  // read at the end of each hold interval it follows F_e/K' within 2 % after a step, where
  // the start-of-interval reading would be a tick late (0 on the first tick).
  imp::HammersteinSettings hs;
  hs.base.length_scale = 1000;
  hs.law.rates = imp::Vector4::Zero();
  imp::HammersteinImpedance ha(hs, {6.25e-4, 5.0, 1e4}, 1e-3);
  imp::ConventionalImpedance conv({}, {0, 0, 1e4}, 1e-3);
  for (int i = 0; i < 20; ++i) {
    const double f = i < 10 ? 5.0 : 4.0;
    const double a = conv.step(0, 0, f, 3, true).dx, b = ha.step(0, 0, f, 3, true).dx;
    EXPECT_NEAR(b, a, (i == 0 || i == 10 ? 0.10 : 0.02) * std::abs(a)) << "tick " << i;
  }
}

TEST(Eq8, WorkingAdaptationOutsideContactRestartsTheBiasAndFreezesOrResetsTheRest) {
  imp::HammersteinSettings hs;
  hs.base.length_scale = 1000;
  hs.outside = imp::OutsideContact::freeze;
  imp::HammersteinImpedance freeze(hs, {6.25e-4, 5.0, 1e4}, 1e-3);
  hs.outside = imp::OutsideContact::reset;
  imp::HammersteinImpedance reset(hs, {6.25e-4, 5.0, 1e4}, 1e-3);
  for (int i = 0; i < 300; ++i) {
    freeze.step(0, 0, 3.5, 3, true);
    reset.step(0, 0, 3.5, 3, true);
  }
  const imp::Vector4 adapted = freeze.alpha();
  EXPECT_GT(adapted[2], 1.0);  // F_e = 0.5 N persists: more gain
  EXPECT_GT(adapted[3], 0.0);  // and a bias that backs x_r off
  freeze.step(0, 0, 0, 3, false);
  reset.step(0, 0, 0, 3, false);
  EXPECT_EQ(freeze.alpha()[2], adapted[2]);
  EXPECT_EQ(freeze.alpha()[3], adapted[3]);  // held until the next contact begins
  freeze.step(0, 0, 3, 3, true);
  EXPECT_EQ(freeze.alpha()[3], 0.0);  // a new contact: the last surface's motion is forgotten
  EXPECT_EQ(freeze.alpha()[2], adapted[2] - 1e-3 * 30 * 0.01 * (adapted[2] - 1.0));  // F_e = 0: leak only
  EXPECT_EQ(reset.alpha(), imp::Vector4(0, 0, 1, 0));
}

TEST(Eq20, HammersteinPaperModeStepIsEq20ThenEq21) {
  // Paper element in mm (1 N/mm, 1 N·s/mm, 1 N·s²/mm), Γ of eq. (26) = diag(1/3, 1/2, 1, 1).
  imp::HammersteinSettings hs;
  hs.base = {.mode = imp::Mode::paper, .length_scale = 1000};
  imp::HammersteinImpedance ha(hs, {1000, 1000, 1000}, 1e-3);
  ha.element().state() << 0.4, 0.25;  // x_st = [M'Δẋ', M'Δx']: Δx'(k) = 0.25 mm
  ha.dx_prev() = 0.2496;
  ha.step(0, 0, 5, 3, true);  // F_e = 2 N
  // s = 1·2/2 · 0.0004/1e-3 + 1/2 · 0.25 = 0.4 + 0.125 = 0.525
  // α2 = 1 − 1e-3 · 1 · 2 · 0.525 = 0.99895; α1 = 0 − 1e-3 · 0.525 → projected to 0;
  // α4 = 0 − 1e-3/3 · 8 · 0.525 → 0; α3 = 0 − 1e-3/2 · 4 · 0.525 → 0.
  EXPECT_NEAR(ha.alpha()[2], 0.99895, 1e-14);
  EXPECT_EQ(ha.alpha()[0], 0.0);
  EXPECT_EQ(ha.alpha()[1], 0.0);
  EXPECT_EQ(ha.alpha()[3], 0.0);
}
