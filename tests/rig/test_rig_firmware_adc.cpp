// The firmware's analog inputs in simavr: ADC0..ADC11 (the pressure transducers on
// ADC8..11 through MUX5), the sampling budget against the 1 ms tick, and the pressures
// the host's calibration makes of the counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "rig/calibration.hpp"
#include "firmware_harness.hpp"

namespace pneuma::rig::testing {
namespace {

constexpr double kVolts = 5.0;  // AVCC = AREF in the emulator

// Sends STATES commands at 1 kHz for `ms` milliseconds (the load of a running graph).
void run_commanded(Harness& h, int ms) {
  for (int i = 0; i < ms; ++i) {
    const std::uint64_t start = h.emu.cycle();
    ASSERT_TRUE(h.exchange(h.states(static_cast<std::uint8_t>(i), 0x55)));
    h.run_us(1000 - (h.emu.cycle() - start) / kCyclesPerUs);
  }
}

TEST(RigFirmwareAdc, EveryChannelIsReportedIncludingAdc8To11) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  // ADC8..11 differ from ADC0..3: a conversion without MUX5 would read the wrong pin
  const double v[RIG_ADC_CHANNELS] = {0.0, 0.625, 1.25, 2.5, 3.75, 4.995, 1.0, 4.0, 0.5, 1.7, 3.3, 4.5};
  for (unsigned ch = 0; ch < RIG_ADC_CHANNELS; ++ch) h.emu.set_analog_v(static_cast<int>(ch), v[ch]);
  h.run_us(2000);
  const auto r = h.exchange(h.states(0, 0));
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status.version, 2);
  for (unsigned ch = 0; ch < RIG_ADC_CHANNELS; ++ch)  // simavr scales by 1023 and truncates
    EXPECT_NEAR(r->status.adc[ch], v[ch] * 1024.0 / kVolts, 2.0) << "ADC" << ch;
}

// A command that arrives at reset is answered only once every channel has been
// converted: no status carries the zeros of an unconverted channel (the host takes the
// answer to its first CONFIG as the first tick's measurements).
TEST(RigFirmwareAdc, TheFirstStatusAfterResetCarriesConvertedChannels) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  for (unsigned ch = 0; ch < RIG_ADC_CHANNELS; ++ch) h.emu.set_analog_v(static_cast<int>(ch), 2.5);
  h.run_us(200);  // the C start-up and the UART's enable; the ADC has not finished a sweep
  ASSERT_LT(h.emu.take_conversions().size(), RIG_ADC_CHANNELS);
  const auto r = h.exchange(h.config(0, 400, 50), 4000);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->status.flags & RIG_F_RESET);
  for (unsigned ch = 0; ch < RIG_ADC_CHANNELS; ++ch) EXPECT_NEAR(r->status.adc[ch], 512, 2) << "ADC" << ch;
}

TEST(RigFirmwareAdc, AnalogInputsClipLikeThePinAndRefuseOtherChannels) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  EXPECT_THROW(h.emu.set_analog_v(16, 1.0), std::out_of_range);
  EXPECT_THROW(h.emu.set_analog_v(-1, 1.0), std::out_of_range);
  EXPECT_THROW(h.emu.set_analog_v(8, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  h.emu.set_analog_v(8, 7.0);
  h.emu.set_analog_v(11, -1.0);
  EXPECT_EQ(h.emu.analog_v(8), kVolts);
  EXPECT_EQ(h.emu.analog_v(11), 0.0);
  h.run_us(2000);
  const auto r = h.exchange(h.states(0, 0));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status.adc[8], 1023);
  EXPECT_EQ(r->status.adc[11], 0);
}

// Round-robin single conversions at prescaler 64: 13 ADC clocks of 4 us = 52 us each
// (plus the interrupt that starts the next), so that the 12 channels take about 0.65 ms,
// inside the 1 ms tick, while the host commands at 1 kHz.
TEST(RigFirmwareAdc, TwelveChannelsAreSampledWithinTheTick) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  h.run_us(2000);
  h.emu.take_conversions();
  run_commanded(h, 30);
  const auto conv = h.emu.take_conversions();
  ASSERT_GT(conv.size(), 12u * 30u);
  std::vector<std::uint64_t> last(RIG_ADC_CHANNELS, 0);
  std::vector<double> step_us;
  double worst_gap_us = 0;
  for (std::size_t i = 0; i < conv.size(); ++i) {
    const int ch = conv[i].channel;
    ASSERT_GE(ch, 0) << "a conversion of another mux setting";
    ASSERT_LT(ch, static_cast<int>(RIG_ADC_CHANNELS)) << "ADC" << ch << " is not wired";
    if (i > 0) {
      ASSERT_EQ(ch, (conv[i - 1].channel + 1) % static_cast<int>(RIG_ADC_CHANNELS)) << "not round-robin at " << i;
      step_us.push_back((conv[i].cycle - conv[i - 1].cycle) / kCyclesPerUs);
    }
    if (last[ch] != 0) worst_gap_us = std::max(worst_gap_us, (conv[i].cycle - last[ch]) / kCyclesPerUs);
    last[ch] = conv[i].cycle;
  }
  std::sort(step_us.begin(), step_us.end());
  const double median = step_us[step_us.size() / 2];
  std::printf(
      "[rig] ADC: %zu conversions in 30 ms with STATES at 1 kHz; one every %.1f us (median, min %.1f, max %.1f); "
      "each of the 12 channels at most every %.1f us (tick 1000 us)\n",
      conv.size(), median, step_us.front(), step_us.back(), worst_gap_us);
  EXPECT_GE(step_us.front(), 52.0 - 0.1);  // faster: a prescaler below 64, 10-bit accuracy lost
  EXPECT_LT(median, 60.0);
  EXPECT_LT(worst_gap_us, 1000.0);
}

// The transducer model (PressureCalibration::volts_at, the data-sheet line of a 0–10 bar
// gauge sensor with 0.5–4.5 V) on ADC8..11, the firmware's counts, the host's calibration:
// several sets of four different pressures, each read by the status built about 0.9 ms
// after the voltages changed (a sweep must have seen them).
TEST(RigFirmwareAdc, PressuresFromTheTransducerVoltagesOnAdc8To11) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  Calibration cal;
  const double bar = 1e5;
  const double sets[][RIG_PRESSURES] = {{0.0, 1.5 * bar, 3.0 * bar, 4.0 * bar},
                                        {4.0 * bar, 0.2 * bar, 2.7 * bar, 6.0 * bar},
                                        {10.0 * bar, 7.5 * bar, 0.05 * bar, 9.9 * bar},
                                        {-0.3 * bar, 0.6 * bar, 5.0 * bar, 3.33 * bar}};
  h.run_us(1000);
  double worst = 0;
  int seq = 0;
  for (const auto& p : sets) {
    for (unsigned k = 0; k < RIG_PRESSURES; ++k)
      h.emu.set_analog_v(static_cast<int>(RIG_ADC_PRESSURE + k), cal.pressure.volts_at(k, p[k]));
    h.run_us(800);
    const auto r = h.exchange(h.states(static_cast<std::uint8_t>(seq++), 0x55));
    ASSERT_TRUE(r);
    Calibration::Reading out{};
    cal.apply(r->status, out);
    EXPECT_TRUE(out.pressure_ok);
    for (unsigned k = 0; k < RIG_PRESSURES; ++k) {
      // one count = 5 V / 1024 = 12.2 mbar; simavr truncates and scales by 1023/1024
      EXPECT_NEAR(out.pressure_pa[k], p[k], 2500.0) << "m" << k + 1 << " at " << p[k] << " Pa";
      worst = std::max(worst, std::abs(out.pressure_pa[k] - p[k]));
    }
    h.run_us(200);
  }
  std::printf("[rig] pressures through the emulated ADC8..11: worst error %.0f Pa (one count = %.0f Pa)\n", worst,
              cal.pressure.range_pa * kVolts / 1024.0 / 4.0);
  // an open wire (the input's pull-down: 0 V) on m2: NaN there, pressure_ok false
  h.emu.set_analog_v(static_cast<int>(RIG_ADC_PRESSURE + 1), 0.0);
  h.run_us(800);
  const auto r = h.exchange(h.states(static_cast<std::uint8_t>(seq), 0x55));
  ASSERT_TRUE(r);
  Calibration::Reading out{};
  cal.apply(r->status, out);
  EXPECT_FALSE(out.pressure_ok);
  EXPECT_TRUE(std::isnan(out.pressure_pa[1]));
  EXPECT_NEAR(out.pressure_pa[0], sets[3][0], 2500.0);
}

}  // namespace
}  // namespace pneuma::rig::testing
