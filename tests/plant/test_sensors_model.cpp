// Sensor models: 13-bit angle quantization and the F/T sensor (plugins/sensors/model).
#include <gtest/gtest.h>

#include <cmath>

#include "sensors/model/ft_sensor.hpp"
#include "sensors/model/quantizer.hpp"

using namespace pneuma::sensors;

TEST(SensorsAngle, ThirteenBitStepOverAFullTurnIs0767mrad) {
  // Δ = 2π / 2^13 = 7.6699e-4 rad = 0.04395°
  const Quantizer q = Quantizer::make(-M_PI, M_PI, 13);
  EXPECT_NEAR(q.step, 7.6699e-4, 1e-8);
  EXPECT_EQ(q(0.0), 0.0);
  EXPECT_NEAR(q(0.4 * q.step), 0.0, 1e-15);
  EXPECT_NEAR(q(0.6 * q.step), q.step, 1e-15);
  EXPECT_NEAR(q(0.3), std::round(0.3 / q.step) * q.step, 1e-12);
}

TEST(SensorsAngle, OutputTakesOnlyCodeValuesAndErrorIsBelowHalfAStep) {
  const Quantizer q = Quantizer::make(-M_PI, M_PI, 13);
  for (double x = -1.0; x < 1.0; x += 1.234e-4) {
    const double y = q(x);
    EXPECT_LE(std::abs(y - x), 0.5 * q.step + 1e-15);
    const double code = (y + M_PI) / q.step;
    EXPECT_NEAR(code, std::round(code), 1e-6);
  }
}

TEST(SensorsAngle, ClampsAtTheCodeRange) {
  const Quantizer q = Quantizer::make(-M_PI, M_PI, 13);
  EXPECT_NEAR(q(10.0), -M_PI + 8191 * q.step, 1e-12);
  EXPECT_NEAR(q(-10.0), -M_PI, 1e-12);
}

namespace {
FtParams ideal() {
  FtParams p;
  p.accuracy = 0.0;
  return p;
}
}  // namespace

TEST(SensorsFt, SaturatesAtThePapersRanges) {
  FtSensor s;
  s.configure(ideal(), 1);
  const FtReading r = s.measure({200.0, -170.0, 600.0, 1.0, -20.0, 0.5});
  EXPECT_EQ(r.wrench[0], 165.0);
  EXPECT_EQ(r.wrench[1], -165.0);
  EXPECT_EQ(r.wrench[2], 495.0);
  EXPECT_EQ(r.wrench[4], -15.0);
  EXPECT_TRUE(r.saturated);
  EXPECT_NEAR(r.force, std::sqrt(165.0 * 165.0 * 2 + 495.0 * 495.0), 1e-9);
  EXPECT_FALSE(s.measure({164.0, 0.0, 494.0, 0.0, 0.0, 0.0}).saturated);
}

TEST(SensorsFt, GainErrorWithinOnePercentAndFixedBySeed) {
  FtSensor a, b, c;
  a.configure(FtParams{}, 5);
  b.configure(FtParams{}, 5);
  c.configure(FtParams{}, 6);
  bool differs = false;
  for (int i = 0; i < 6; ++i) {
    EXPECT_LE(std::abs(a.gains()[i] - 1.0), 0.01);
    EXPECT_EQ(a.gains()[i], b.gains()[i]);
    differs = differs || a.gains()[i] != c.gains()[i];
  }
  EXPECT_TRUE(differs);
  const FtReading r = a.measure({10.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(r.wrench[0], 10.0 * a.gains()[0], 1e-12);
  EXPECT_NEAR(r.force, 10.0, 0.1 + 1e-12);
}

TEST(SensorsFt, BiasAndNoiseStatistics) {
  FtParams p = ideal();
  p.bias = {0.5, 0, 0, 0, 0, 0};
  p.force_noise_std = 0.2;
  FtSensor s;
  s.configure(p, 3);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double x = s.measure({1.0, 0, 0, 0, 0, 0}).wrench[0];
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.5, 4 * 0.2 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.2, 0.01);
}

TEST(SensorsFt, DelayInTicks) {
  FtParams p = ideal();
  p.delay_ticks = 3;
  FtSensor s;
  s.configure(p, 1);
  for (int k = 0; k < 10; ++k) {
    const double out = s.measure({static_cast<double>(k + 1), 0, 0, 0, 0, 0}).wrench[0];
    EXPECT_EQ(out, k < 3 ? 0.0 : static_cast<double>(k + 1 - 3)) << k;
  }
}
