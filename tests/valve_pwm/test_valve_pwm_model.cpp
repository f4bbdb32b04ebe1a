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

// ---- valve_pwm.modes: fill / hold / vent per muscle ----
#include "pneuma/model/valves.hpp"

TEST(ValvePwmModes, FillHoldAndVentPerMuscleWithTheMinimumPulse) {
  ModePwm pwm;
  pwm.configure(20, 3);  // 20 ms period, 3 ms minimum pulse
  // m1 fills at 50 %, m2 holds, m3 vents at 25 %, m4 asks for 10 % (2 ticks < 3: rounded to 3)
  std::array<int, 8> open{};
  for (int k = 0; k < 20; ++k) {
    const auto v = pwm.step({0.5, 0.0, -0.25, 0.1});
    for (int j = 0; j < 8; ++j) open[j] += v[j];
    if (k == 0) {
      EXPECT_TRUE(v[0] && !v[1] && !v[2] && !v[3] && !v[4] && v[5] && v[6] && !v[7]);
    }
  }
  EXPECT_EQ(open, (std::array<int, 8>{10, 0, 0, 0, 0, 5, 3, 0}));
  // A command changed within a period waits for the next one.
  const auto v = pwm.step({-1.0, 1.0, 0.0, 0.0});
  EXPECT_TRUE(!v[0] && v[1] && v[2] && !v[3] && !v[4] && !v[5]);
}

TEST(ValvePwmModes, NanHoldsAndTheSwitchCounterCountsEveryChange) {
  ModePwm pwm;
  pwm.configure(10, 2);
  pneuma::model::SwitchCounter count;
  for (int k = 0; k < 100; ++k) count.count(pwm.step({0.5, std::nan(""), 0.0, -0.2}));
  // m1 inlet: 10 periods of one 5-tick pulse = 20 changes; m4 exhaust: one 2-tick pulse per period
  EXPECT_EQ(count.switches(), (std::array<std::int64_t, 8>{20, 0, 0, 0, 0, 0, 0, 20}));
  EXPECT_EQ(pneuma::model::safe_valves(true), (pneuma::model::Valves{false, true, false, true, false, true, false, true}));
  EXPECT_EQ(pneuma::model::safe_valves(false), pneuma::model::Valves{});
}
