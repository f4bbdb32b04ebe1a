// Graph-level tests of the plant, sensors and valve_pwm plugins: YAML graphs are loaded,
// run, and their logged signals checked against hand calculations.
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

TEST(PlantGraph, SensorsQuantizeTheAngleAndSaturateTheForce) {
  // θ_Y = 0.5 rad, 0.3494 rad past the point: 34.94 mm · 10 N/mm = 349.4 N along the tangent,
  // Fx = −F cos 0.5 = −306.6 N saturates at −165 N; the angle reads in steps of 2π/8192.
  const auto run = run_yaml(R"(
tick: 1ms
duration: 0.5s
blocks:
  ref:   {type: basic.constant, params: {value: [0, 0.5]}}
  servo: {type: plant.servo, params: {env: paper_fixed}, inputs: {theta_ref: ref.y}}
  enc:   {type: sensors.angle, inputs: {theta: servo.theta}}
  ft:    {type: sensors.ft, params: {torque_range: [50, 50, 50]}, inputs: {wrench: servo.wrench}}
log: {signals: ["enc.theta[1]", "servo.theta[1]", "ft.wrench[0]", ft.saturated, ft.force, servo.force]}
)");
  ASSERT_FALSE(run.result.faulted) << run.result.reason;
  const double step = 2.0 * M_PI / 8192.0;
  const auto& enc = run.column("enc.theta[1]");
  const auto& th = run.column("servo.theta[1]");
  for (std::size_t k = 0; k < enc.size(); k += 7) {
    EXPECT_NEAR(std::remainder(enc[k] + M_PI, step), 0.0, 1e-9);
    EXPECT_LE(std::abs(enc[k] - th[k]), 0.5 * step + 1e-12);
  }
  EXPECT_EQ(run.column("ft.wrench[0]").back(), -165.0);
  EXPECT_EQ(run.column("ft.saturated").back(), 1.0);
  EXPECT_EQ(run.at("ft.saturated", 0.0), 0.0);
  EXPECT_NEAR(run.column("servo.force").back(), 1e4 * 0.1 * (0.5 - kThetaE), 1e-6);
}

TEST(PlantGraph, PwmGoesToItsSafeStateOnAFault) {
  // 0/0 makes the antagonist's command NaN: the graph faults and the PWM puts every inlet
  // closed and every exhaust open (safe_state: exhaust). NaN duties alone would close all.
  const std::string graph = R"(
tick: 1ms
duration: 1s
blocks:
  num:  {type: basic.constant, params: {value: [0, 0]}}
  den:  {type: basic.constant, params: {value: [DEN, DEN]}}
  q:    {type: basic.product, params: {op: "/", size: 2}, inputs: {u1: num.y, u2: den.y}}
  map:  {type: valve_pwm.antagonist, inputs: {command: q.y}}
  pwm:  {type: valve_pwm.pwm, params: {safe_state: SAFE}, inputs: {duty: map.duty}}
log: {signals: all}
)";
  const auto with = [&](const char* den, const char* safe) {
    std::string g = graph;
    for (std::size_t at; (at = g.find("DEN")) != std::string::npos;) g.replace(at, 3, den);
    g.replace(g.find("SAFE"), 4, safe);
    return run_yaml(g);
  };
  const auto healthy = with("1", "exhaust");
  EXPECT_FALSE(healthy.result.faulted) << healthy.result.reason;
  EXPECT_EQ(healthy.result.ticks, 1000);

  const auto bad = with("0", "exhaust");
  ASSERT_TRUE(bad.result.faulted);
  for (int k = 0; k < 8; ++k)
    EXPECT_EQ(bad.column("pwm.valves[" + std::to_string(k) + "]").back(), k % 2 == 1 ? 1.0 : 0.0) << k;
  const auto hold = with("0", "hold");
  ASSERT_TRUE(hold.result.faulted);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(hold.column("pwm.valves[" + std::to_string(k) + "]").back(), 0.0) << k;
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
