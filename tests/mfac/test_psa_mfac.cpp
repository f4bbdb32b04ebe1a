// Eq. (23)–(25): PSA-MFAC.
#include <gtest/gtest.h>

#include <cmath>

#include "mfac/psa_mfac.hpp"

namespace mf = pneuma::mfac;

TEST(Eq23, PhiEstimateConvergesOnAKnownFirstOrderPlant) {
  // y(k+1) = 0.9 y(k) + 0.2 u(k) tracking a ramp: in the steady ramp Δu is constant and
  // Δy/Δu is the plant's DC gain 0.2 / (1 − 0.9) = 2, the pseudo partial derivative φ.
  // Eq. (23)'s gain is η Δu² / (μ + Δu²): with Δu ≈ 5e-4 a small μ is what lets φ̂ move
  // (with the paper's μ = 1 it moves by ~1e-7 of the error per tick).
  mf::MfacParams p{.mu = 1e-6, .rho = 0.5, .lambda = 1, .phi0 = 0.5, .u_min = -1e9, .u_max = 1e9};
  mf::PsaMfac c(p);
  double y = 0;
  for (int k = 0; k < 20000; ++k) {
    const double u = c.step(1e-3 * k, y);
    y = 0.9 * y + 0.2 * u;
  }
  EXPECT_NEAR(c.phi(), 2.0, 1e-6);
}

TEST(Eq23, OneStepEqualsHandCalculation) {
  // φ̂(0) = 0.5, Δu(0) = u(0) = ρ φ̂/(λ + φ̂²)·er = 0.1·0.5/0.35·1 = 0.142857…
  mf::PsaMfac c({.phi0 = 0.5});
  const double u0 = c.step(1.0, 0.0);
  EXPECT_NEAR(u0, 0.1 * 0.5 / (0.1 + 0.25), 1e-15);
  // k = 1: Δy = 0.1; φ̂ = 0.5 + 1·Δu/(1 + Δu²)·(0.1 − 0.5 Δu)
  const double du = u0;
  const double phi1 = 0.5 + du / (1 + du * du) * (0.1 - 0.5 * du);
  const double u1 = c.step(1.0, 0.1);
  EXPECT_NEAR(c.phi(), phi1, 1e-15);
  EXPECT_NEAR(u1, u0 + 0.1 * phi1 / (0.1 + phi1 * phi1) * 0.9, 1e-15);
}

TEST(Eq23, ResetToPhi1OnSmallInputChangeOrSignFlip) {
  mf::PsaMfac c({.phi0 = 0.5, .epsilon = 1e-5});
  c.step(0.0, 0.0);  // er = 0: Δu = 0 next tick
  c.step(0.0, 0.3);  // Δu(k−1) = 0 ≤ ε: reset despite Δy
  EXPECT_EQ(c.phi(), 0.5);
  mf::PsaMfac d({.phi0 = 0.5});
  d.step(1.0, 0.0);   // Δu > 0
  d.step(1.0, -5.0);  // Δy ≪ 0 would turn φ̂ negative: reset
  EXPECT_EQ(d.phi(), 0.5);
}

TEST(Eq24, OutputIsLimitedWithoutWindup) {
  mf::PsaMfac c({.rho = 1, .lambda = 0.01, .phi0 = 1, .u_min = -1, .u_max = 1});
  for (int k = 0; k < 1000; ++k) EXPECT_LE(c.step(10.0, 0.0), 1.0);
  EXPECT_EQ(c.u(), 1.0);
  // The error reverses: u leaves the limit on the very first tick (no stored excess).
  EXPECT_LT(c.step(-10.0, 0.0), 1.0);
}

TEST(Eq25, PaperFormAsPrinted) {
  mf::MfacParams p{.mode = mf::Mode::paper, .period_s = 1e-3};
  mf::PsaMfac c(p);
  c.step(1.0, 0.0);  // er(0) = 1, er(−1) := er(0): g = 0, μ −= ve·er = 1 − 1 = 0
  EXPECT_DOUBLE_EQ(c.eta(), 1.0);
  EXPECT_DOUBLE_EQ(c.mu(), 0.0);
  EXPECT_DOUBLE_EQ(c.lambda(), 0.1 + 1.0);
  c.step(1.0, 0.5);  // er = 0.5: g = |(0.5 − 1)/1e-3 · 0.5| = 250
  EXPECT_DOUBLE_EQ(c.eta(), 1.0 - 250);
  EXPECT_DOUBLE_EQ(c.rho(), 0.1 + 250);
  EXPECT_DOUBLE_EQ(c.ve(), 1.0 - 250);
  EXPECT_DOUBLE_EQ(c.mu(), 0.0 - 1.0 * 0.5);
  EXPECT_DOUBLE_EQ(c.lambda(), 1.1 + (1.0 - 250) * 0.5);
  EXPECT_LT(c.eta(), 0.0);  // DESIGN §4.7: outside (0, 1] at once
}

TEST(Eq25, WorkingFormIsScaledAndStaysInItsRanges) {
  mf::MfacParams p{.period_s = 1e-3, .adapt_gain = 1e-3};
  mf::PsaMfac c(p);
  double y = 0;
  for (int k = 0; k < 5000; ++k) {
    const double u = c.step(std::sin(0.01 * k) > 0 ? 1.0 : -1.0, y);
    y = 0.95 * y + 0.1 * u;
    ASSERT_GE(c.eta(), p.eta_min);
    ASSERT_LE(c.eta(), 1.0);
    ASSERT_GE(c.rho(), p.rho_min);
    ASSERT_LE(c.rho(), 1.0);
    ASSERT_GE(c.mu(), p.mu_min);
    ASSERT_LE(c.mu(), p.mu_max);
    ASSERT_GE(c.lambda(), p.lambda_min);
    ASSERT_LE(c.lambda(), p.lambda_max);
  }
  EXPECT_NE(c.rho(), p.rho);  // it did adjust
}
