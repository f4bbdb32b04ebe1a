// Eq. (14) and (15): the Lyapunov matrix P of the Hammerstein adaptive law.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "impedance/lyapunov.hpp"
#include "pneuma/model/linear_element.hpp"

namespace imp = pneuma::impedance;

namespace {
using Kcm = pneuma::model::ElementParams;  // (M', C', K')
// The paper's element (mm, N), the working fast element (DESIGN §4.6), and others.
const Kcm kCases[] = {{1, 1, 1}, {1e-4, 0.06, 10}, {0.5, 3, 2}, {0.1, 60, 10000}, {7, 5, 0.3}};

Eigen::Matrix2d a_eq11(const Kcm& p) {
  Eigen::Matrix2d a;
  a << -p.c / p.m, -p.k / p.m, 1, 0;
  return a;
}
}  // namespace

TEST(Eq14, SolvedPSatisfiesLyapunovEquationTo1e12) {
  for (const auto& p : kCases) {
    const Eigen::Matrix2d a = a_eq11(p);
    const Eigen::Matrix2d pm = imp::solve_lyapunov(a, Eigen::Matrix2d::Identity());
    const Eigen::Matrix2d residual = pm * a + a.transpose() * pm + Eigen::Matrix2d::Identity();
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, pm.cwiseAbs().maxCoeff()))
        << "K'=" << p.k << " C'=" << p.c << " M'=" << p.m;
    EXPECT_GT(pm.determinant(), 0.0);  // symmetric positive definite
    EXPECT_GT(pm(0, 0), 0.0);
  }
}

TEST(Eq14, LinearElementAIsEq11) {
  const pneuma::model::LinearElement e({.m = 0.5, .c = 3, .k = 2}, 1e-3);
  EXPECT_DOUBLE_EQ(e.a()(0, 0), -6.0);
  EXPECT_DOUBLE_EQ(e.a()(0, 1), -4.0);
  EXPECT_DOUBLE_EQ(e.a()(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(e.a()(1, 1), 0.0);
}

TEST(Eq15, P11AndP12EqualPrintedFormulas) {
  for (const auto& p : kCases) {
    const Eigen::Matrix2d pm = imp::solve_lyapunov(a_eq11(p), Eigen::Matrix2d::Identity());
    const double p11 = p.m * (p.k + p.m) / (2 * p.c * p.k);
    const double p12 = p.m / (2 * p.k);
    EXPECT_NEAR(pm(0, 0), p11, 1e-12 * p11);
    EXPECT_NEAR(pm(0, 1), p12, 1e-12 * p12);
    EXPECT_NEAR(pm(1, 0), p12, 1e-12 * p12);
    // DESIGN §4.3's P22 and the closed form agree with the solver.
    const double p22 = (p.k * (p.m + p.k) + p.c * p.c) / (2 * p.c * p.k);
    EXPECT_NEAR(pm(1, 1), p22, 1e-12 * p22);
    EXPECT_LT((imp::p_closed_form(p) - pm).cwiseAbs().maxCoeff(), 1e-12 * pm.norm());
  }
}

TEST(Eq15, PrintedP22SolvesEq14OnlyAtUnitParameters) {
  const Eigen::Matrix2d unit = imp::p_eq15_printed({1, 1, 1});
  EXPECT_DOUBLE_EQ(unit(1, 1), 1.5);  // (1 + 1 + 1) / 2 = (1·2 + 1) / 2
  const Eigen::Matrix2d a1 = a_eq11({1, 1, 1});
  EXPECT_LT((unit * a1 + a1.transpose() * unit + Eigen::Matrix2d::Identity()).norm(), 1e-15);

  const Kcm p{.m = 0.5, .c = 3, .k = 2};
  const Eigen::Matrix2d printed = imp::p_eq15_printed(p);
  const Eigen::Matrix2d a = a_eq11(p);
  const Eigen::Matrix2d residual = printed * a + a.transpose() * printed + Eigen::Matrix2d::Identity();
  // Only the (1,2) and (2,2) entries involve P22: −b P11 − a P12 + P22 ≠ 0.
  EXPECT_GT(std::abs(residual(0, 1)), 0.1);
  EXPECT_NEAR(residual(0, 0), 0.0, 1e-12);
}
