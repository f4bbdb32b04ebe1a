// Eq. (9)–(12): the linear element discretised exactly; its sampled step response equals
// the analytic solution of M Δẍ' + C Δẋ' + K Δx' = v for v a unit step.
#include <gtest/gtest.h>

#include <cmath>

#include "pneuma/model/linear_element.hpp"

namespace model = pneuma::model;

namespace {
/// Step response of m y'' + c y' + k y = 1, y(0) = y'(0) = 0.
double analytic_step(double m, double c, double k, double t) {
  const double wn = std::sqrt(k / m), z = c / (2 * std::sqrt(k * m)), yinf = 1 / k;
  if (z < 1) {
    const double wd = wn * std::sqrt(1 - z * z);
    return yinf * (1 - std::exp(-z * wn * t) * (std::cos(wd * t) + z * wn / wd * std::sin(wd * t)));
  }
  if (z == 1) return yinf * (1 - std::exp(-wn * t) * (1 + wn * t));
  const double s1 = -wn * (z - std::sqrt(z * z - 1)), s2 = -wn * (z + std::sqrt(z * z - 1));
  return yinf * (1 + (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s1 - s2));
}

void expect_step_matches(double m, double c, double k, double T, int n) {
  model::LinearElement e({m, c, k}, T);
  double worst = 0;
  for (int i = 0; i <= n; ++i) {
    const double y = e.output(1.0);
    worst = std::max(worst, std::abs(y - analytic_step(m, c, k, i * T)));
    e.advance(1.0);
  }
  EXPECT_LT(worst, 1e-9 / k) << "M=" << m << " C=" << c << " K=" << k;
}
}  // namespace

TEST(Eq9, StepResponseUnderdampedPaperElementMatchesAnalytic) {
  expect_step_matches(1, 1, 1, 1e-3, 20000);  // ζ = 0.5, 0.16 Hz: the paper's K'=C'=M'=1
}
TEST(Eq9, StepResponseWorkingElementMatchesAnalytic) {
  expect_step_matches(1e-4, 0.06, 10, 1e-3, 200);  // ζ ≈ 0.95, 50 Hz (DESIGN §4.6)
}
TEST(Eq9, StepResponseOverdampedAndCriticalMatchAnalytic) {
  expect_step_matches(0.5, 3, 2, 1e-3, 5000);
  expect_step_matches(1, 2, 1, 1e-2, 2000);  // ζ = 1 exactly
}
TEST(Eq9, ExactDiscretisationIsNotForwardEuler) {
  // Forward Euler of eq. (10) gives Δx'(2T) = T²/M' = 1e-6; the exact response is
  // ≈ (2T)²/(2M') = 2e-6.
  model::LinearElement e({1, 1, 1}, 1e-3);
  e.advance(1.0);
  e.advance(1.0);
  EXPECT_NEAR(e.output(0), analytic_step(1, 1, 1, 2e-3), 1e-15);
  EXPECT_GT(e.output(0), 1.9e-6);
}
TEST(Eq6, FirstOrderElementMatchesAnalytic) {
  // C Δẋ' + K Δx' = 1: Δx'(t) = (1 − e^{−K t / C}) / K.
  model::LinearElement e({0, 0.5, 4}, 1e-3);
  for (int i = 0; i < 2000; ++i) {
    EXPECT_NEAR(e.output(1.0), (1 - std::exp(-4 * i * 1e-3 / 0.5)) / 4, 1e-14);
    e.advance(1.0);
  }
}
TEST(Eq6, StaticElementIsFeedthroughFeOverK) {
  model::LinearElement e({0, 0, 10000}, 1e-3);  // K_d = 10 N/mm, C_d = M_d = 0 (paper §IV)
  EXPECT_DOUBLE_EQ(e.output(3.0), 3e-4);
  e.advance(3.0);
  EXPECT_DOUBLE_EQ(e.output(-1.0), -1e-4);
}
TEST(Eq6, RejectsElementWithoutStiffnessOrDamping) {
  EXPECT_THROW(model::LinearElement({0, 0, 0}, 1e-3), std::invalid_argument);
  EXPECT_THROW(model::LinearElement({-1, 1, 1}, 1e-3), std::invalid_argument);
}
