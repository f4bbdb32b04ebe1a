// Valve PWM and the antagonistic mapping (plugins/valve_pwm/model).
#include <gtest/gtest.h>

#include "valve_pwm/model/antagonist.hpp"
#include "valve_pwm/model/pwm.hpp"

using namespace pneuma::valve_pwm;

TEST(ValvePwm, OpenTicksPerPeriodFollowTheDuty) {
  Pwm p;
  p.configure(40, 10);  // 25 Hz at 1 ms, 10 ms minimum pulse
  EXPECT_EQ(p.on_ticks(0.5), 20);
  EXPECT_EQ(p.on_ticks(0.3), 12);
  EXPECT_EQ(p.on_ticks(0.1), 0);   // 4 ms < min pulse / 2 → off
  EXPECT_EQ(p.on_ticks(0.15), 10); // 6 ms → the minimum pulse
  EXPECT_EQ(p.on_ticks(0.92), 40); // 3 ms gap → fully on
  EXPECT_EQ(p.on_ticks(0.85), 30); // 6 ms gap → the minimum gap
  EXPECT_EQ(p.on_ticks(1.7), 40);
  EXPECT_EQ(p.on_ticks(-1.0), 0);
}

TEST(ValvePwm, ComplementaryDutiesNeverOverlapAndFillThePeriod) {
  Pwm p;
  p.configure(40, 0);
  Pwm::Duties d{0.3, 0.7, 0.55, 0.45, 0, 1, 1, 0};
  int in_open = 0, ex_open = 0;
  for (int t = 0; t < 40; ++t) {
    const auto v = p.step(d);
    EXPECT_FALSE(v[0] && v[1]) << t;
    EXPECT_TRUE(v[0] || v[1]) << t;
    EXPECT_FALSE(v[2] && v[3]) << t;
    in_open += v[0];
    ex_open += v[1];
  }
  EXPECT_EQ(in_open, 12);
  EXPECT_EQ(ex_open, 28);
}

TEST(ValvePwm, DutyIsLatchedAtThePeriodStart) {
  Pwm p;
  p.configure(20, 0);
  Pwm::Duties d{};
  d[0] = 0.5;
  int open = 0;
  for (int t = 0; t < 20; ++t) {
    if (t == 5) d[0] = 1.0;  // ignored until the next period
    open += p.step(d)[0];
  }
  EXPECT_EQ(open, 10);
  for (int t = 0; t < 20; ++t) open += p.step(d)[0];
  EXPECT_EQ(open, 30);
}

TEST(ValveAntagonist, PositiveCommandRaisesTheEvenMuscles) {
  const Antagonist a{0.5, 0.5};
  const auto d = a(0.4, -1.0);
  // θ_X: muscle 2 (agonist) 0.5 + 0.2, muscle 1 0.5 − 0.2; complementary exhausts.
  EXPECT_DOUBLE_EQ(d[2], 0.7);
  EXPECT_DOUBLE_EQ(d[3], 0.3);
  EXPECT_DOUBLE_EQ(d[0], 0.3);
  EXPECT_DOUBLE_EQ(d[1], 0.7);
  // θ_Y at −1: muscle 4 empties, muscle 3 fills.
  EXPECT_DOUBLE_EQ(d[6], 0.0);
  EXPECT_DOUBLE_EQ(d[7], 1.0);
  EXPECT_DOUBLE_EQ(d[4], 1.0);
  EXPECT_DOUBLE_EQ(d[5], 0.0);
}

TEST(ValveAntagonist, CoContractionAtZeroCommandAndClamping) {
  const Antagonist a{0.3, 0.8};
  const auto d = a(0.0, 2.0);
  EXPECT_DOUBLE_EQ(d[0], 0.3);
  EXPECT_DOUBLE_EQ(d[2], 0.3);
  EXPECT_DOUBLE_EQ(d[6], 1.0);  // 0.3 + 0.8 clipped
  EXPECT_DOUBLE_EQ(d[4], 0.0);  // 0.3 − 0.8 clipped
}
