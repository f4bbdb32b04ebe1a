// Eq. (8), (12), (17), (20), (21), (26): the static element and the adaptive law.
#include <gtest/gtest.h>

#include <cmath>

#include "impedance/hammerstein_impedance.hpp"
#include "impedance/hammerstein_law.hpp"
#include "impedance/lyapunov.hpp"
#include "pneuma/model/hammerstein.hpp"

namespace imp = pneuma::impedance;
namespace model = pneuma::model;
using imp::Vector4;

TEST(Eq12, RegressorIsCubicSquareLinearOne) {
  const Vector4 u = model::regressor(2.0);
  EXPECT_EQ(u, Vector4(8, 4, 2, 1));
}

TEST(Eq8, StaticMapWithAlpha0IsTheConventionalModel) {
  const Vector4 a0(0, 0, 1, 0);  // [α4, α3, α2, α1] (DESIGN §4.4)
  for (double fe : {-3.0, 0.0, 0.5, 10.0}) EXPECT_EQ(model::static_map(a0, fe), fe);
  // V = α4 F³ + α3 F² + α2 F + α1
  EXPECT_DOUBLE_EQ(model::static_map(Vector4(0.5, 0.25, 2, 0.125), 2.0), 4 + 1 + 4 + 0.125);
}

TEST(Eq26, GammaIsInverseSumsOfTheLinearElement) {
  const Vector4 g = model::gamma_eq26({.m = 0.5, .c = 3, .k = 2});
  EXPECT_DOUBLE_EQ(g[0], 1 / 5.5);
  EXPECT_DOUBLE_EQ(g[1], 1 / 5.0);
  EXPECT_DOUBLE_EQ(g[2], 1 / 3.0);
  EXPECT_DOUBLE_EQ(g[3], 1 / 2.0);
  // The controller builds Γ itself from SI parameters 0.5 N·s²/mm, 3 N·s/mm, 2 N/mm with
  // length_unit mm: the same numbers, times gamma_scale.
  imp::HammersteinSettings s;
  s.base.mode = imp::Mode::paper;
  s.base.length_scale = 1000;
  EXPECT_EQ(imp::HammersteinImpedance(s, {.m = 500, .c = 3000, .k = 2000}, 1e-3).gamma(), g);
  s.gamma_scale = 4;
  EXPECT_EQ(imp::HammersteinImpedance(s, {.m = 500, .c = 3000, .k = 2000}, 1e-3).gamma(), 4 * g);
  // gamma_rule values: taken as given (internal units), scaled.
  s.gamma_rule = imp::GammaRule::values;
  s.gamma_values = Vector4(1, 2, 3, 4);
  EXPECT_EQ(imp::HammersteinImpedance(s, {.m = 500, .c = 3000, .k = 2000}, 1e-3).gamma(), Vector4(4, 8, 12, 16));
}

TEST(Eq20, OneStepOfTheDiscreteAdaptiveLawEqualsHandCalculation) {
  // K' = 2, C' = 3, M' = 0.5, T = 1 ms, F_e = 1.5, Δx'(k) = 0.2, Δx'(k−1) = 0.19
  // s = M'²(K'+M')/(2C'K') (Δx'(k) − Δx'(k−1))/T + M'²/(2K') Δx'(k)
  //   = 0.25·2.5/12 · 10 + 0.25/4 · 0.2 = 0.5208333… + 0.0125 = 0.5333333…
  // α4 = 0.1 − 1e-3 · (1/5.5) · 3.375 · 0.5333… = 0.0996727272…
  // α3 = 0.2 − 1e-3 · (1/5)   · 2.25  · 0.5333… = 0.19976
  // α2 = 1.0 − 1e-3 · (1/3)   · 1.5   · 0.5333… = 0.9997333…
  // α1 = 0.3 − 1e-3 · (1/2)   · 1     · 0.5333… = 0.2997333…
  const model::ElementParams e{.m = 0.5, .c = 3, .k = 2};
  const Vector4 a = imp::adapt_eq20(Vector4(0.1, 0.2, 1.0, 0.3), model::gamma_eq26(e), 1.5, 0.2, 0.19, e, 1e-3);
  EXPECT_NEAR(a[0], 0.09967272727272727, 1e-15);
  EXPECT_NEAR(a[1], 0.19976, 1e-15);
  EXPECT_NEAR(a[2], 0.9997333333333334, 1e-15);
  EXPECT_NEAR(a[3], 0.2997333333333333, 1e-15);
}

TEST(Eq20, IsEq17WithBackwardDifferenceOfTheState) {
  // Bᵀ P x_st with x_st = [M'Δẋ', M'Δx'] and Δẋ' ≈ (Δx'(k) − Δx'(k−1))/T equals eq. (20)'s s.
  const double k = 2, c = 3, m = 0.5, T = 1e-3, dx = 0.2, dxp = 0.19;
  const Eigen::Matrix2d p = imp::p_closed_form({m, c, k});
  const double bpx = p(0, 0) * m * (dx - dxp) / T + p(0, 1) * m * dx;
  const Vector4 g(1, 1, 1, 1), a0(0, 0, 1, 0);
  const Vector4 by17 = a0 - T * g.cwiseProduct(model::regressor(0.7)) * bpx;
  EXPECT_LT((imp::adapt_eq20(a0, g, 0.7, dx, dxp, {m, c, k}, T) - by17).norm(), 1e-15);
}

TEST(Eq21, ProjectionKeepsAlphaInTheClosedBounds) {
  const double big = 1e6;
  for (double v : {-big, -1.0, 0.0, 0.5, 1.0, 5.0, 10.0, 20.0, big}) {
    const Vector4 a = imp::project_eq21(Vector4(v, v, v, v));
    EXPECT_GE(a[0], 0.0);
    EXPECT_LE(a[0], 1.0);  // α4 ∈ (0, 1]
    EXPECT_GE(a[1], 0.0);
    EXPECT_LE(a[1], 10.0);  // α3 ∈ (0, 10]
    EXPECT_GE(a[2], 0.0);   // α2 > 0
    EXPECT_GE(a[3], 0.0);
    EXPECT_LE(a[3], 1.0);  // α1 ∈ (0, 1]
  }
  // Inside the bounds nothing moves.
  const Vector4 inside(0.5, 3, 2, 0.25);
  EXPECT_EQ(imp::project_eq21(inside), inside);
  EXPECT_EQ(imp::project_eq21(Vector4(2, 11, 7, -1)), Vector4(1, 10, 7, 0));
}
