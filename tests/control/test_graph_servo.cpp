// Graph-level acceptance tests on the ideal position servo (plant.servo) with the paper's
// fixed linear environment (env: paper_fixed, K_e = 10 N/mm at 8.63°), loading the graphs
// in configs/control/.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "graph_helpers.hpp"

namespace ct = pneuma::control_test;
using pneuma::testing::run_yaml;

namespace {

std::string config(const std::string& name) {
  std::ifstream f(std::string(PNEUMA_SOURCE_DIR) + "/configs/control/" + name);
  std::stringstream s;
  s << f.rdbuf();
  if (s.str().empty()) throw std::runtime_error("cannot read configs/control/" + name);
  return s.str();
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  if (p == std::string::npos) throw std::runtime_error("'" + from + "' not in the graph");
  return text.replace(p, from.size(), to);
}

}  // namespace

TEST(GraphServo, ConventionalLatchedSteadyForceErrorBelow1uNForFr0_3_10) {
  for (double fr : {0.0, 3.0, 10.0}) {
    const auto r = run_yaml(with(config("servo_conventional.yaml"), "force_ref: 3", "force_ref: " + std::to_string(fr)));
    const double t_in = ct::first_time_above(r, "judge.contact", 0.5);
    ASSERT_GT(t_in, 0.5) << "F_r = " << fr;
    ASSERT_LT(t_in, 1.2) << "F_r = " << fr;
    const double err = ct::max_abs_error(r, "servo.force", fr, t_in + 1.0, 4.5);
    EXPECT_LT(err, 1e-6) << "F_r = " << fr;
    std::printf("F_r = %4.1f N: contact at %.3f s, max |F - F_r| over [%.2f, 4.5] s = %.3g N\n", fr, t_in,
                t_in + 1.0, err);
  }
}

TEST(GraphServo, HammersteinWorkingSteadyForceError) {
  // The working law's bias α1 is an integral state: what the approach wound into it decays
  // with the slow PI root ≈ r1/(2α2) ≈ 5 /s, so 1 s after contact a few 0.1 mN remain
  // (the conventional law is at 1e-12 N) and 2.5 s after contact nothing does.
  for (double fr : {0.0, 3.0, 10.0}) {
    const auto r = run_yaml(with(config("servo_hammerstein.yaml"), "force_ref: 3", "force_ref: " + std::to_string(fr)));
    const double t_in = ct::first_time_above(r, "judge.contact", 0.5);
    ASSERT_GT(t_in, 0.5) << "F_r = " << fr;
    const double err = ct::max_abs_error(r, "servo.force", fr, t_in + 1.0, 4.5);
    const double late = ct::max_abs_error(r, "servo.force", fr, t_in + 2.5, 4.5);
    EXPECT_LT(err, 1e-3) << "F_r = " << fr;
    EXPECT_LT(late, 1e-5) << "F_r = " << fr;
    std::printf("HA F_r = %4.1f N: max |F - F_r| = %.3g N from 1 s, %.3g N from 2.5 s, alpha2(4 s) = %.6f\n", fr, err,
                late, r.at("imp.alpha[2]", 4.0));
  }
}

TEST(GraphServo, SafetySupervisorTripsWhenTheForceLimitIsCrossedValvesSafeWithinOneTick) {
  // F_r = 10 N against an 8 N limit: the supervisor sees the servo's contact force.
  std::string g = with(config("servo_conventional.yaml"), "force_ref: 3", "force_ref: 10");
  g = with(g, "log: {signals: [", R"(  sup:
    type: safety.supervisor
    params: {force_limit: 8N, safe_state: exhaust}
    inputs: {valves: [true, false, true, false, true, false, true, false], force: servo.force,
             theta: servo.theta, sensor: servo.wrench, monitor: imp.x_r, reset: false}
log: {signals: [sup.valves, sup.tripped, sup.reason, )");
  const auto r = run_yaml(g);
  const auto& f = r.column("servo.force");
  std::size_t k = 0;
  while (k < f.size() && f[k] <= 8.0) ++k;
  ASSERT_LT(k, f.size());
  EXPECT_EQ(r.column("sup.tripped")[k - 1], 0.0);
  EXPECT_EQ(r.column("sup.tripped")[k], 1.0);
  EXPECT_EQ(r.column("sup.reason")[k], 2.0);
  EXPECT_EQ(r.column("sup.valves[0]")[k - 1], 1.0);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(r.column("sup.valves[" + std::to_string(i) + "]")[k], i % 2 == 1 ? 1.0 : 0.0);
  EXPECT_EQ(r.column("sup.tripped").back(), 1.0);  // latched; no reset given
}

TEST(GraphServo, HammersteinWorkingRejectsTheOldGammaScaleAndAnAlpha0OutsideItsBounds) {
  // The normalised eq. 17 law needed gamma_scale 1e6; the force-error law's rates are in
  // 1/s, so an old graph must fail loudly instead of adapting 1e6 times too fast.
  const std::string g = config("servo_hammerstein.yaml");
  auto first_error = [&](const std::string& from, const std::string& to) {
    const auto d = pneuma::testing::check_yaml(with(g, from, to));
    return d.empty() ? std::string() : d.front().str();
  };
  const std::string scale = first_error("outside: reset", "outside: reset\n      gamma_scale: 1e6");
  EXPECT_NE(scale.find("gamma_scale"), std::string::npos) << scale;
  EXPECT_NE(scale.find("<= 100"), std::string::npos) << scale;
  const std::string a0 = first_error("alpha0: [0, 0, 1, 0]", "alpha0: [0, 0, 5, 0]");
  EXPECT_NE(a0.find("alpha0"), std::string::npos) << a0;
  EXPECT_EQ(first_error("outside: reset", "outside: reset\n      gamma_scale: 100"), "");
  // mode paper keeps eq. 26's Γ and any scale
  EXPECT_EQ(pneuma::testing::check_yaml(config("servo_hammerstein_paper.yaml")).size(), 0u);
}
