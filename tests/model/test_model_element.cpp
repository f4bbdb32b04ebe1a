// Eq. (8)–(12): the Hammerstein model of pneuma/model/hammerstein.hpp — the exact ZOH of
// the linear element with its Van Loan sensitivities, and the simulation with forward
// sensitivities that identification fits by — against finite differences, and against the
// element stepped one tick at a time as the controller steps it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "pneuma/model/hammerstein.hpp"
#include "pneuma/model/linear_element.hpp"

namespace model = pneuma::model;

namespace {

// The paper's element (mm, N), the working ones (DESIGN §4.6, servo_hammerstein.yaml), SI.
const model::ElementParams kElements[] = {
    {1, 1, 1}, {1e-4, 0.06, 10}, {6.25e-7, 0.005, 10}, {0.5, 3, 2}, {0.1, 60, 1e4}};

model::ElementParams bumped(model::ElementParams p, int j, double h) {
  (j == 0 ? p.m : j == 1 ? p.c : p.k) += h;
  return p;
}

std::vector<double> levels(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> level(-8.0, 8.0);
  std::vector<double> u(n);
  double v = level(rng);
  for (int k = 0; k < n; ++k) u[k] = (k % 37 == 0) ? (v = level(rng)) : v;
  return u;
}

}  // namespace

TEST(Eq10_11, ElementIsTheStateFormOfEq11AndItsZoh) {
  const model::LinearElement e({.m = 0.5, .c = 3, .k = 2}, 1e-3);
  EXPECT_EQ(e.order(), model::ElementOrder::second_order);
  EXPECT_DOUBLE_EQ(e.a()(0, 0), -6.0);  // −C/M
  EXPECT_DOUBLE_EQ(e.a()(0, 1), -4.0);  // −K/M
  // Ad = Σ (AT)ⁿ/n!, Bd = Σ Aⁿ Tⁿ⁺¹/(n+1)! B with B = [1, 0]ᵀ (the series to 12 terms).
  Eigen::Matrix2d ad = Eigen::Matrix2d::Zero(), term = Eigen::Matrix2d::Identity();
  Eigen::Vector2d bd = Eigen::Vector2d::Zero();
  for (int n = 0; n < 12; ++n) {
    ad += term;
    bd += term.col(0) * 1e-3 / (n + 1);
    term = term * e.a() * 1e-3 / (n + 1);
  }
  EXPECT_LT((e.ad() - ad).norm(), 1e-15);
  EXPECT_LT((e.bd() - bd).norm(), 1e-18);
  EXPECT_NEAR(e.bd()[1], 0.5e-6, 2e-9);  // ≈ T²/2: Δx' = T²/(2M') after one step of v = 1
}

TEST(Eq10_11, ParametersConvertOnceToTheLengthUnit) {
  // 10 N/mm = 1e4 N/m: the paper's mm and N reading (DESIGN §4.9).
  const model::ElementParams mm = model::ElementParams{.m = 0.1, .c = 60, .k = 1e4}.in_length_unit(1000);
  EXPECT_DOUBLE_EQ(mm.m, 1e-4);
  EXPECT_DOUBLE_EQ(mm.c, 0.06);
  EXPECT_DOUBLE_EQ(mm.k, 10.0);
}

TEST(Eq10_11, VanLoanSensitivitiesMatchFiniteDifferences) {
  for (const auto& p : kElements) {
    const double t = 1e-3;
    const model::ElementSensitivity s = model::LinearElement(p, t).sensitivity();
    for (int j = 0; j < 3; ++j) {
      const double th = j == 0 ? p.m : j == 1 ? p.c : p.k, h = 1e-6 * th;
      const model::LinearElement e(p, t), hi(bumped(p, j, h), t), lo(bumped(p, j, -h), t);
      const Eigen::Matrix2d dad = (hi.ad() - lo.ad()) / (2 * h);
      const Eigen::Vector2d dbd = (hi.bd() - lo.bd()) / (2 * h);
      // Central differences: truncation ~h², rounding ~ε |value| / h.
      const double round_a = 1e-15 * e.ad().norm() / h, round_b = 1e-15 * e.bd().norm() / h;
      EXPECT_LT((s.dad[j] - dad).norm(), 1e-5 * dad.norm() + round_a) << "M=" << p.m << " θ" << j;
      EXPECT_LT((s.dbd[j] - dbd).norm(), 1e-5 * dbd.norm() + round_b) << "M=" << p.m << " θ" << j;
    }
  }
}

TEST(Eq10_11, SensitivitiesNeedASecondOrderElement) {
  EXPECT_THROW(model::LinearElement({.m = 0, .c = 0.5, .k = 4}, 1e-3).sensitivity(), std::invalid_argument);
}

TEST(Eq8_12, SimulationIsTheElementSteppedOnTheStaticMap) {
  // The batch simulation identification fits with and the tick-by-tick stepping of the
  // controller are one arithmetic: bit-identical outputs.
  const model::Vector4 alpha(0.004, 0.02, 1.0, 0.2);
  const auto u = levels(3000, 1);
  for (const auto& p : kElements) {
    const model::LinearElement e0(p, 1e-3);
    std::vector<double> y(u.size());
    model::simulate(e0, alpha, u, Eigen::Vector2d(0.3, -0.02), y.data());
    model::LinearElement e = e0;
    e.state() = e.state_of(0.3, -0.02);
    for (std::size_t k = 0; k < u.size(); ++k) {
      ASSERT_EQ(y[k], e.output(0.0)) << "M=" << p.m << " k=" << k;
      e.advance(model::static_map(alpha, u[k]));
    }
  }
}

TEST(Eq8_12, ForwardSensitivitiesOfTheSimulationMatchFiniteDifferences) {
  const int n = 400;
  const auto u = levels(n, 2);
  const model::Vector4 alpha(0.004, 0.02, 1.0, 0.2);
  const Eigen::Vector2d z0(0.5, 0.1);
  for (const auto& p : {kElements[1], kElements[3]}) {
    const model::LinearElement e(p, 1e-3);
    const model::ElementSensitivity ds = e.sensitivity();
    std::vector<double> y(n), sens(n * model::kSensitivities);
    double z_end[2], s_end[2 * model::kSensitivities];
    model::simulate(e, alpha, u, z0, y.data(), &ds, sens.data(), z_end, s_end);
    // θ = [α4 α3 α2 α1 M' C' K' Δẋ'0 Δx'0]
    const double theta[9] = {alpha[0], alpha[1], alpha[2], alpha[3], p.m, p.c, p.k, z0[0], z0[1]};
    for (int j = 0; j < model::kSensitivities; ++j) {
      // y is linear in α and the initial state (any step is exact), not in (M', C', K').
      const bool linear = j < 4 || j >= 7;
      const double h = linear ? 0.1 * std::max(std::abs(theta[j]), 1.0) : 1e-6 * std::abs(theta[j]);
      auto run = [&](double dh, std::vector<double>& out, double* ze) {
        model::Vector4 a = alpha;
        model::ElementParams q = p;
        Eigen::Vector2d z = z0;
        if (j < 4) a[j] += dh;
        else if (j < 7) q = bumped(p, j - 4, dh);
        else z[j - 7] += dh;
        model::simulate(model::LinearElement(q, 1e-3), a, u, z, out.data(), nullptr, nullptr, ze);
      };
      std::vector<double> yp(n), ym(n);
      double zp[2], zm[2];
      run(h, yp, zp);
      run(-h, ym, zm);
      double worst = 0, scale = 0;
      for (int k = 0; k < n; ++k) {
        const double fd = (yp[k] - ym[k]) / (2 * h);
        worst = std::max(worst, std::abs(sens[k * 9 + j] - fd));
        scale = std::max(scale, std::abs(fd));
      }
      EXPECT_LT(worst, 1e-5 * scale + 1e-12) << "M=" << p.m << " parameter " << j;
      for (int i = 0; i < 2; ++i) {
        const double fd = (zp[i] - zm[i]) / (2 * h);
        EXPECT_NEAR(s_end[i * 9 + j], fd, 1e-5 * std::abs(fd) + 1e-12 * scale)
            << "end state " << i << " parameter " << j;
      }
    }
  }
}

TEST(Eq8_12, SimulationStartsFromThePhysicalState) {
  // At rest at Δx'0 with V_e = K' Δx'0 (α1 = K' Δx'0, α2 = 0), the model stays there.
  const model::HammersteinParams h{model::Vector4(0, 0, 0, 10 * 0.25), {.m = 1e-4, .c = 0.06, .k = 10}};
  const std::vector<double> fe(500, 3.0);
  for (double y : model::simulate_hammerstein(h, fe, 1e-3, 0.0, 0.25)) EXPECT_NEAR(y, 0.25, 1e-12);
}

TEST(Eq26, GammaIsBuiltFromTheElementInMCKOrder) {
  const model::Vector4 g = model::gamma_eq26({.m = 1e-4, .c = 0.06, .k = 10});
  EXPECT_DOUBLE_EQ(g[0], 1 / (10 + 0.06 + 1e-4));  // γ1 ↔ α4: 1/(K'+C'+M')
  EXPECT_DOUBLE_EQ(g[1], 1 / 10.06);                // γ2 ↔ α3: 1/(K'+C')
  EXPECT_DOUBLE_EQ(g[2], 1 / 0.06);                 // γ3 ↔ α2: 1/C'
  EXPECT_DOUBLE_EQ(g[3], 1 / 10.0);                 // γ4 ↔ α1: 1/K'
}
