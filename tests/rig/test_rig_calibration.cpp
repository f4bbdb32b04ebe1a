// rig.serial's conversion of the firmware's counts (calibration.hpp) and its pressure
// parameters, without the emulator.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rig/calibration.hpp"
#include "graph_fixture.hpp"

namespace pneuma::rig {
namespace {

rig_status status_with(std::uint8_t version, std::uint16_t counts) {
  rig_status s{};
  s.version = version;
  for (unsigned k = 0; k < (version >= 2 ? RIG_ADC_CHANNELS : RIG_ADC_CHANNELS_V1); ++k) s.adc[k] = counts;
  return s;
}

// The data-sheet line of a 0–10 bar gauge transducer with a ratiometric 0.5–4.5 V output:
// 0.5 V at 0 bar, 2.5 V at 5 bar, 4.5 V at 10 bar, 0.4 V per bar.
TEST(RigCalibration, DefaultTransducerLine) {
  const PressureCalibration p;
  for (unsigned k = 0; k < RIG_PRESSURES; ++k) {
    EXPECT_DOUBLE_EQ(p.pressure_pa(k, 0.5), 0.0);
    EXPECT_DOUBLE_EQ(p.pressure_pa(k, 2.5), 5e5);
    EXPECT_DOUBLE_EQ(p.pressure_pa(k, 4.5), 10e5);
    EXPECT_DOUBLE_EQ(p.pressure_pa(k, 0.9), 1e5);
    EXPECT_DOUBLE_EQ(p.volts_at(k, 3e5), 1.7);
    EXPECT_DOUBLE_EQ(p.pressure_pa(k, 0.25), -0.625e5);  // the band's edges are valid
    EXPECT_DOUBLE_EQ(p.pressure_pa(k, 4.75), 10.625e5);
    EXPECT_TRUE(std::isnan(p.pressure_pa(k, 0.24)));  // open wire (pull-down)
    EXPECT_TRUE(std::isnan(p.pressure_pa(k, 4.76)));  // short to the supply
    EXPECT_TRUE(std::isnan(p.pressure_pa(k, std::nan(""))));
  }
}

TEST(RigCalibration, PerTransducerZeroAndSpan) {
  PressureCalibration p;
  p.range_pa = 6e5;
  p.v_zero = {0.45, 0.5, 0.55, 0.5};
  p.v_full = {4.5, 4.4, 4.5, 4.6};
  EXPECT_DOUBLE_EQ(p.pressure_pa(0, 0.45), 0.0);
  EXPECT_NEAR(p.pressure_pa(1, 4.4), 6e5, 1e-9);
  EXPECT_NEAR(p.pressure_pa(2, 0.55 + 3.95 / 2), 3e5, 1e-9);
  EXPECT_NEAR(p.pressure_pa(3, 0.5 + 4.1 / 6), 1e5, 1e-9);
  for (unsigned k = 0; k < RIG_PRESSURES; ++k) EXPECT_NEAR(p.pressure_pa(k, p.volts_at(k, 2.2e5)), 2.2e5, 1e-9);
}

// Counts to volts (ADC = V_in · 1024 / V_ref) and the version-2 status to pressures.
TEST(RigCalibration, Version2StatusGivesPressures) {
  Calibration cal;
  Calibration::Reading r{};
  cal.apply(status_with(2, 512), r);  // 2.5 V everywhere
  for (unsigned i = 0; i < RIG_ADC_CHANNELS; ++i) EXPECT_DOUBLE_EQ(r.volts[i], 2.5);
  for (unsigned k = 0; k < RIG_PRESSURES; ++k) EXPECT_DOUBLE_EQ(r.pressure_pa[k], 5e5);
  EXPECT_TRUE(r.pressure_ok);
  rig_status s = status_with(2, 512);
  s.adc[RIG_ADC_PRESSURE + 2] = 20;  // 0.098 V: m3's wire is open
  cal.apply(s, r);
  EXPECT_FALSE(r.pressure_ok);
  EXPECT_TRUE(std::isnan(r.pressure_pa[2]));
  EXPECT_DOUBLE_EQ(r.pressure_pa[3], 5e5);
  EXPECT_NEAR(r.volts[RIG_ADC_PRESSURE + 2], 20 * 5.0 / 1024, 1e-15);
}

// A version-1 status has no ADC8..11: NaN volts and pressures, pressure_ok false; the
// F/T and angle channels are converted as before.
TEST(RigCalibration, Version1StatusHasNoPressures) {
  Calibration cal;
  cal.theta_gain = {2.0, 2.0};
  cal.theta_zero_v = {2.0, 2.0};
  Calibration::Reading r{};
  cal.apply(status_with(1, 512), r);
  EXPECT_FALSE(r.pressure_ok);
  for (unsigned k = 0; k < RIG_PRESSURES; ++k) {
    EXPECT_TRUE(std::isnan(r.pressure_pa[k]));
    EXPECT_TRUE(std::isnan(r.volts[RIG_ADC_PRESSURE + k]));
  }
  EXPECT_DOUBLE_EQ(r.theta[0], 1.0);
  EXPECT_DOUBLE_EQ(r.volts[7], 2.5);
}

std::string rig_graph(const std::string& params) {
  return "tick: 1ms\nduration: 1s\nblocks:\n"
         "  d: {type: basic.constant, params: {value: [0, 0, 0, 0, 0, 0, 0, 0]}}\n"
         "  rig: {type: rig.serial, params: {command: duty, " +
         params + "}, inputs: {duty: d.y}}\n";
}

void expect_error(const std::string& params, const std::string& needle) {
  const auto d = pneuma::testing::check_yaml(rig_graph(params));
  ASSERT_FALSE(d.empty()) << params;
  bool found = false;
  for (const auto& e : d) found = found || e.message.find(needle) != std::string::npos;
  EXPECT_TRUE(found) << "no error with '" << needle << "' for " << params << "; first: " << d[0].str();
}

TEST(RigSerialConfig, PressureParametersAreChecked) {
  EXPECT_TRUE(pneuma::testing::check_yaml(rig_graph("pressures: true, pressure_range: 6bar")).empty());
  expect_error("pressures: true, pressure_v_valid: [4, 1]", "pressure_v_valid");
  expect_error("pressure_v_zero: [0.5, 0.5, 2, 0.5], pressure_v_full: [4.5, 4.5, 2.05, 4.5]", "transducer m3");
  expect_error("pressure_v_zero: [0.5, 0.5, 0.5]", "pressure_v_zero");
  expect_error("pressures: true, connect_timeout: 0", "connect_timeout");
}

// The pressure ports exist with pressures: true only (a graph that reads them without
// it is refused at load, naming the port).
TEST(RigSerialConfig, PressurePortsNeedPressuresTrue) {
  const std::string reader = "  p: {type: basic.gain, inputs: {u: \"rig.pressure[0]\"}}\n";
  EXPECT_TRUE(pneuma::testing::check_yaml(rig_graph("pressures: true") + reader).empty());
  const auto d = pneuma::testing::check_yaml(rig_graph("pressures: false") + reader);
  ASSERT_FALSE(d.empty());
  EXPECT_NE(d[0].message.find("pressure"), std::string::npos) << d[0].str();
}

}  // namespace
}  // namespace pneuma::rig
