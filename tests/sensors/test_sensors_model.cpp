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

// ---- sensors.pressure: gauge transducer with lag, offset, noise and quantization ----
#include "sensors/model/pressure_sensor.hpp"

namespace {
PressureParams exact_pressure() {
  PressureParams p;
  p.resolution_pa = 0.0;
  return p;
}
std::array<double, 4> all(double v) { return {v, v, v, v}; }
}  // namespace

TEST(SensorsPressure, ReadsGaugeAtTheFirstSampleAndQuantizesToTheTenBitStep) {
  PressureParams p;  // 12.2 mbar step: 10 bar over 0.5–4.5 V of a 5 V, 10-bit ADC
  EXPECT_NEAR(p.resolution_pa, 10e5 / 819.2, 1e-9);
  PressureSensor s;
  s.configure(p, 1e-3, 7);
  const auto m = s.measure(all(101325.0 + 2.5e5));
  const double code = std::nearbyint(2.5e5 / p.resolution_pa);
  for (double v : m) EXPECT_DOUBLE_EQ(v, code * p.resolution_pa);
  EXPECT_LE(std::abs(m[0] - 2.5e5), 0.5 * p.resolution_pa);
}

TEST(SensorsPressure, FirstOrderLagIsTheExactDiscretisation) {
  PressureParams p = exact_pressure();
  p.lag_s = 0.005;
  PressureSensor s;
  s.configure(p, 1e-3, 1);
  s.measure(all(101325.0));  // starts at 0 bar gauge
  double y = 0.0;
  for (int k = 1; k <= 20; ++k) {
    y = s.measure(all(101325.0 + 1e5))[2];
    // step response of τẏ + y = u sampled at T: 1 − e^(−kT/τ)
    EXPECT_NEAR(y, 1e5 * (1.0 - std::exp(-k * 1e-3 / 0.005)), 1e-6) << k;
  }
}

TEST(SensorsPressure, OffsetAndClampAtZeroAndFullScale) {
  PressureParams p = exact_pressure();
  p.offset_pa = {1000.0, -2000.0, 0.0, 0.0};
  PressureSensor s;
  s.configure(p, 1e-3, 1);
  const auto m = s.measure({101325.0 + 5e4, 101325.0 + 1000.0, 50000.0, 101325.0 + 20e5});
  EXPECT_DOUBLE_EQ(m[0], 5e4 + 1000.0);
  EXPECT_DOUBLE_EQ(m[1], 0.0);   // −1000 Pa clamps at the transducer's zero
  EXPECT_DOUBLE_EQ(m[2], 0.0);   // below atmosphere
  EXPECT_DOUBLE_EQ(m[3], 10e5);  // above full scale
}

TEST(SensorsPressure, NoiseHasTheConfiguredStdAndRepeatsWithTheSeed) {
  PressureParams p = exact_pressure();
  p.noise_std_pa = 500.0;
  PressureSensor a, b;
  a.configure(p, 1e-3, 42);
  b.configure(p, 1e-3, 42);
  double s2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const auto x = a.measure(all(101325.0 + 3e5));
    const auto y = b.measure(all(101325.0 + 3e5));
    ASSERT_EQ(x, y);
    s2 += (x[1] - 3e5) * (x[1] - 3e5);
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 500.0, 15.0);
}
