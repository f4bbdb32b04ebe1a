// lab.admittance: the law against its equation, then the block in pneuma's servo
// loop, run by the pneuma that find_package found (its log read back and checked).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "admittance_law.hpp"

namespace {

constexpr double kT = 1e-3, kTau = 5e-3, kKd = 1e4;  // the graph's tick, tau_f and K_d

TEST(AdmittanceLaw, StepResponseIsTheFirstOrderLag) {
  // τ_f Δẋ' + Δx' = e/K_d from rest under a constant e: Δx'(k) = (1 − a^k)·e/K_d
  const lab::AdmittanceLaw law(kKd, kTau, kT);
  const double a = std::exp(-kT / kTau), e = 2.0;
  double dx = 0.0;
  for (int k = 1; k <= 50; ++k) {
    dx = law.step(dx, e);
    EXPECT_NEAR(dx, (1.0 - std::pow(a, k)) * e / kKd, 1e-17) << "k = " << k;
  }
  EXPECT_DOUBLE_EQ(law.pole(), a);
}

TEST(AdmittanceLaw, ZeroTauIsTheStaticConventionalLaw) {
  const lab::AdmittanceLaw law(kKd, 0.0, kT);
  EXPECT_DOUBLE_EQ(law.step(0.123, 3.0), 3.0 / kKd);  // Δx' = (F − F_r)/K_d, eq. 4–6 with C_d = M_d = 0
}

// The CSV log of `pneuma run`: one vector per column, by header name.
std::map<std::string, std::vector<double>> read_log(const std::string& path) {
  std::map<std::string, std::vector<double>> cols;
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream h(line); std::getline(h, cell, ',');) names.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream r(line);
    for (std::size_t i = 0; i < names.size() && std::getline(r, cell, ','); ++i) cols[names[i]].push_back(std::stod(cell));
  }
  return cols;
}

TEST(AdmittanceGraph, HoldsTheForceAndStepsTheLawInContact) {
  const std::string log = ::testing::TempDir() + "lab_servo.csv";
  const std::string cmd = std::string("\"") + PNEUMA_EXE + "\" run \"" + GRAPH + "\" --plugin-path \"" + PLUGIN_DIR +
                          "\" --duration 5s --log \"" + log + "\"";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto c = read_log(log);
  const auto &t = c["t"], &f = c["servo.force"], &contact = c["judge.contact"], &dx = c["imp.dx"];
  ASSERT_EQ(t.size(), 5000u);
  const double a = std::exp(-kT / kTau);
  std::size_t in_contact = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (contact[k] != 1.0 || contact[k - 1] != 1.0) continue;
    ++in_contact;
    ASSERT_NEAR(dx[k], a * dx[k - 1] + (1 - a) * (f[k] - 3.0) / kKd, 1e-15) << "t = " << t[k];
    if (t[k] >= 1.5 && t[k] <= 4.5) ASSERT_NEAR(f[k], 3.0, 1e-3) << "t = " << t[k];  // F_r = 3 N held (an integral law)
  }
  EXPECT_GT(in_contact, 3000u);  // in contact from about 0.9 s to past 4.5 s
}

}  // namespace
