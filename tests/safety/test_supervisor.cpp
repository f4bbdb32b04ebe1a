// The safety supervisor's trip, latch and reset logic.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "safety/supervisor.hpp"

namespace sf = pneuma::safety;
using sf::Reason;

namespace {
const std::array<double, 2> kTheta{0.1, 0.2};
const std::array<double, 6> kWrench{0, 0, 1, 0, 0, 0};
}  // namespace

TEST(Supervisor, TripsOnForceAboveLimitAndLatchesUntilReset) {
  sf::Supervisor s({.force_limit_n = 20});
  EXPECT_EQ(s.step(19.9, kTheta, kWrench, {}), Reason::none);
  EXPECT_EQ(s.step(20.1, kTheta, kWrench, {}), Reason::force_limit);
  EXPECT_TRUE(s.just_tripped());
  EXPECT_EQ(s.step(0.0, kTheta, kWrench, {}), Reason::force_limit);  // latched
  EXPECT_FALSE(s.just_tripped());
  s.reset();
  EXPECT_EQ(s.step(0.0, kTheta, kWrench, {}), Reason::none);
}

TEST(Supervisor, ResetWhileTheConditionHoldsDoesNotClear) {
  sf::Supervisor s({.force_limit_n = 20});
  s.step(30, kTheta, kWrench, {});
  s.reset();
  EXPECT_EQ(s.step(30, kTheta, kWrench, {}), Reason::force_limit);
}

TEST(Supervisor, NonFiniteAnywhereWinsOverOtherReasons) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  sf::Supervisor a;
  EXPECT_EQ(a.step(nan, kTheta, kWrench, {}), Reason::non_finite);
  sf::Supervisor b;
  const std::array<double, 2> th{0.1, inf};
  EXPECT_EQ(b.step(100, th, kWrench, {}), Reason::non_finite);
  sf::Supervisor c;
  const std::array<double, 3> extra{0, nan, 0};
  EXPECT_EQ(c.step(1, kTheta, kWrench, extra), Reason::non_finite);
}

TEST(Supervisor, AngleOutOfRange) {
  sf::Supervisor s({.theta_min_rad = {-0.5, -0.1}, .theta_max_rad = {0.5, 0.6}});
  const std::array<double, 2> ok{0.4, 0.55}, low{0.0, -0.2};
  EXPECT_EQ(s.step(0, ok, kWrench, {}), Reason::none);
  EXPECT_EQ(s.step(0, low, kWrench, {}), Reason::angle_range);
}

TEST(Supervisor, StaleSensorAfterStaleTicksIdenticalSamples) {
  sf::Supervisor s({.stale_ticks = 3});
  std::array<double, 6> w = kWrench;
  EXPECT_EQ(s.step(0, kTheta, w, {}), Reason::none);
  w[0] = 1e-12;  // any change restarts the count
  EXPECT_EQ(s.step(0, kTheta, w, {}), Reason::none);
  EXPECT_EQ(s.step(0, kTheta, w, {}), Reason::none);  // unchanged 1
  EXPECT_EQ(s.step(0, kTheta, w, {}), Reason::none);  // 2
  EXPECT_EQ(s.step(0, kTheta, w, {}), Reason::stale_sensor);  // 3
  EXPECT_STREQ(sf::reason_text(s.reason()), "safety: stale sensor (value unchanged)");
}
