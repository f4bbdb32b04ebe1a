// Graph-level tests of the plant with the sensors and valve_pwm plugins: YAML graphs are
// loaded, run, and their logged signals checked against hand calculations. The sensor and
// PWM blocks alone are tested in tests/sensors and tests/valve_pwm (BlockHarness).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <filesystem>

#include "graph_fixture.hpp"

using pneuma::testing::run_file;
using pneuma::testing::run_yaml;

namespace {
std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}
const double kThetaE = std::atan2(15.0, 98.87);  // the paper's fixed environment, 8.63°
const double kLimit = 40.0 * M_PI / 180.0;
}  // namespace

TEST(PlantGraph, OpenLoopFullInflationOfMuscle4DrivesThetaYToItsEndStop) {
  // Duty 1 on muscle 4's inlet and muscle 3's exhaust, all else closed. Expected rest on
  // the end stop: 40° + 0.56909 N·m / 500 N·m/rad = 0.699270 rad (see test_plant_wrist.cpp).
  const auto run = run_yaml(R"(
tick: 1ms
duration: 3s
blocks:
  duty:  {type: basic.constant, params: {value: [0, 0, 0, 0, 0, 1, 1, 0]}}
  pwm:   {type: valve_pwm.pwm, inputs: {duty: duty.y}}
  wrist: {type: plant.wrist, params: {p0: [1.01325bar, 1.01325bar, 1.01325bar, 1.01325bar]}, inputs: {valves: pwm.valves}}
log: {signals: ["wrist.theta[0]", "wrist.theta[1]", "wrist.pressure[2]", "wrist.pressure[3]", "wrist.length[3]"]}
)");
  ASSERT_FALSE(run.result.faulted) << run.result.reason;
  const auto& ty = run.column("wrist.theta[1]");
  EXPECT_GT(run.at("wrist.theta[1]", 0.2), 0.01) << "moves the right way (muscle 4 raises θ_Y)";
  EXPECT_NEAR(ty.back(), 0.699270, 5e-5);
  EXPECT_GT(*std::max_element(ty.begin(), ty.end()), kLimit);
  for (double x : run.column("wrist.theta[0]")) EXPECT_EQ(x, 0.0);
  EXPECT_NEAR(run.column("wrist.pressure[3]").back(), 5.01325e5, 10.0);
  EXPECT_NEAR(run.column("wrist.pressure[2]").back(), 1.01325e5, 10.0);
  EXPECT_LT(run.column("wrist.length[3]").back(), 0.17) << "the inflated muscle shortened";
}

TEST(PlantGraph, AntagonistCommandMinusOneDrivesThetaYToTheLowerStop) {
  const auto run = run_yaml(R"(
tick: 1ms
duration: 3s
blocks:
  u:     {type: basic.constant, params: {value: [0, -1]}}
  map:   {type: valve_pwm.antagonist, inputs: {command: u.y}}
  pwm:   {type: valve_pwm.pwm, inputs: {duty: map.duty}}
  wrist: {type: plant.wrist, inputs: {valves: pwm.valves}}
log: {signals: ["wrist.theta[0]", "wrist.theta[1]"]}
)");
  ASSERT_FALSE(run.result.faulted) << run.result.reason;
  EXPECT_LT(run.at("wrist.theta[1]", 0.3), -0.01);
  EXPECT_LT(run.column("wrist.theta[1]").back(), -kLimit);
  EXPECT_NEAR(run.column("wrist.theta[1]").back(), -kLimit, 2e-3);
  EXPECT_NEAR(run.column("wrist.theta[0]").back(), 0.0, 1e-3) << "θ_X co-contracted at c0 = 0.5";
}

TEST(PlantGraph, IdealServoPressingALinearEnvironmentGivesKeTimesPenetrationAtRest) {
  // θ_ref = θ_e + 3 mrad → 0.3 mm of arc, F = 10 N/mm · 0.3 mm = 3 N (eq. 2).
  const auto run = run_yaml(R"(
tick: 1ms
duration: 1s
blocks:
  ref:   {type: basic.constant, params: {value: [0, )" + num(kThetaE + 3e-3) + R"(]}}
  servo: {type: plant.servo, params: {env: paper_fixed, tau: 20ms}, inputs: {theta_ref: ref.y}}
log: {signals: [servo.force, servo.penetration, servo.in_contact, "servo.wrench[4]", "servo.x_ee[0]"]}
)");
  ASSERT_FALSE(run.result.faulted) << run.result.reason;
  const double f = run.column("servo.force").back(), pen = run.column("servo.penetration").back();
  EXPECT_NEAR(pen, 3e-4, 1e-9);
  EXPECT_NEAR(f, 1e4 * pen, 1e-6);
  EXPECT_NEAR(f, 3.0, 1e-5);
  EXPECT_EQ(run.column("servo.in_contact").back(), 1.0);
  EXPECT_NEAR(run.column("servo.wrench[4]").back(), -f * 0.1, 1e-9) << "Ty = −F·R";
  EXPECT_EQ(run.at("servo.force", 0.0), 0.0) << "starts out of contact at θ = 0";
}

TEST(PlantGraph, CompliantServoStillGivesKeTimesPenetration) {
  const auto run = run_yaml(R"(
tick: 1ms
duration: 2s
blocks:
  ref:   {type: basic.constant, params: {value: [0, )" + num(kThetaE + 3e-3) + R"(]}}
  servo: {type: plant.servo, params: {rigid: false, stiffness: 50, damping: 0.5}, inputs: {theta_ref: ref.y}}
log: {signals: [servo.force, servo.penetration]}
)");
  ASSERT_FALSE(run.result.faulted) << run.result.reason;
  EXPECT_NEAR(run.column("servo.force").back(), 1e4 * run.column("servo.penetration").back(), 1e-6);
  EXPECT_NEAR(run.column("servo.force").back(), 1.0, 1e-4) << "3 mrad split 2:1 between servo and environment";
}

TEST(PlantGraph, EveryDemoConfigRuns) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator("configs/plant")) {
    if (f.path().extension() != ".yaml") continue;
    ++n;
    const auto run = run_file(f.path().string(), 0.5);
    EXPECT_FALSE(run.result.faulted) << f.path() << ": " << run.result.reason;
    EXPECT_GE(run.result.ticks, 500) << f.path();
  }
  EXPECT_GE(n, 3);
}
