// The real firmware ELF in simavr: the UART fed and read, the valve pins watched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "firmware_harness.hpp"
#include "frame_util.hpp"

namespace pneuma::rig::testing {
namespace {

TEST(RigFirmware, BootsVentedAndAnswersWithTheResetFlag) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  h.run_us(5000);
  EXPECT_EQ(h.emu.porta(), RIG_VENT_MASK);
  const auto r = h.exchange(h.states(7, 0x55));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->seq, 7);
  EXPECT_TRUE(r->status.flags & RIG_F_RESET);
  EXPECT_FALSE(r->status.flags & RIG_F_VENTED);
  EXPECT_EQ(r->status.valves, 0x55);
  EXPECT_EQ(r->status.commands_ok, 1);
  const auto r2 = h.exchange(h.states(8, 0x0F));
  ASSERT_TRUE(r2);
  EXPECT_FALSE(r2->status.flags & RIG_F_RESET);
  h.run_us(200);
  EXPECT_EQ(h.emu.porta(), 0x0F);
}

// A STATES command (7 bytes) and its version-2 status (42 bytes) at 1 Mbaud: 490 us on
// the wire at 8N1's 10 bits a byte. simavr's UART counts 11 bits a byte and has no
// transmit buffer (an interrupt during a byte delays the next), so the emulator's figures
// are longer than the chip's.
TEST(RigFirmware, RoundTripInSimulatedTime) {
  SKIP_WITHOUT_EMULATOR();
  constexpr double kStatusBytes = RIG_LEN_STATUS + RIG_OVERHEAD;
  Harness h;
  h.run_us(1000);
  std::vector<double> rtt_us;
  for (int i = 0; i < 50; ++i) {
    const auto r = h.exchange(h.states(static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i)));
    ASSERT_TRUE(r) << "no status for command " << i;
    ASSERT_EQ(r->seq, i);
    ASSERT_EQ(r->frame_bytes, kStatusBytes);
    ASSERT_EQ(r->status.version, 2);
    // + one byte time: the last byte leaves the wire 10 us after it is written to UDR0.
    rtt_us.push_back((r->last_byte_cycle - r->sent_cycle) / kCyclesPerUs + 10.0);
    h.run_us(1000 - rtt_us.back());
  }
  std::sort(rtt_us.begin(), rtt_us.end());
  std::printf(
      "[rig] STATES round trip (7-byte command, %.0f-byte status, 1 Mbaud): min %.1f us, median %.1f us, max %.1f us\n",
      kStatusBytes, rtt_us.front(), rtt_us[rtt_us.size() / 2], rtt_us.back());
  EXPECT_GE(rtt_us.front(), (7 + kStatusBytes) * 10.0);         // a faster answer would mean a wrong baud rate
  EXPECT_LE(rtt_us.back(), (7 + kStatusBytes) * 11.0 + 250.0);  // parse + status build ~200 us on the 16 MHz AVR
  const auto d = h.exchange(h.duty(50, std::vector<std::uint8_t>(8, 128).data()));
  ASSERT_TRUE(d);
  const double duty_rtt = (d->last_byte_cycle - d->sent_cycle) / kCyclesPerUs + 10.0;
  std::printf("[rig] DUTY round trip (14-byte command, %.0f-byte status): %.1f us\n", kStatusBytes, duty_rtt);
  EXPECT_GE(duty_rtt, (14 + kStatusBytes) * 10.0);
  EXPECT_LE(duty_rtt, 1000.0);  // must fit in the 1 ms tick
}

// Duty measured on the pins over 4 whole PWM periods while the host refreshes at 1 kHz.
double measure_duty(const std::vector<AvrEmulator::Edge>& edges, int valve, std::uint64_t from, std::uint64_t to) {
  std::uint64_t high = 0, t = from;
  bool level = false;
  for (const auto& e : edges) {
    if (e.cycle <= from) {
      level = (e.porta >> valve) & 1;
      continue;
    }
    if (e.cycle >= to) break;
    if (level) high += e.cycle - t;
    t = e.cycle;
    level = (e.porta >> valve) & 1;
  }
  if (level) high += to - t;
  return static_cast<double>(high) / static_cast<double>(to - from);
}

void check_duties(std::uint16_t period_100us) {
  Harness h;
  h.run_us(500);
  ASSERT_TRUE(h.exchange(h.config(0, period_100us, 50)));
  EXPECT_TRUE(h.replies.back().status.flags & RIG_F_CONFIG);
  const std::uint8_t duty[8] = {64, 191, 128, 26, 255, 0, 153, 85};
  const double period_us = period_100us * 100.0;
  std::uint64_t t_first = 0;
  const int ms = static_cast<int>(6 * period_us / 1000);
  for (int i = 0; i < ms; ++i) {
    const auto r = h.exchange(h.duty(static_cast<std::uint8_t>(i + 1), duty));
    ASSERT_TRUE(r);
    if (i == 0) t_first = r->last_byte_cycle;
    h.run_us(1000 - (h.emu.cycle() - r->sent_cycle) / kCyclesPerUs);
  }
  // the duties take effect at the period that starts on the first duty command's tick
  const std::uint64_t from = t_first + static_cast<std::uint64_t>(period_us * kCyclesPerUs);
  const std::uint64_t to = from + static_cast<std::uint64_t>(4 * period_us * kCyclesPerUs);
  double worst = 0;
  for (int k = 0; k < 8; ++k) {
    const double want = std::lround(duty[k] * period_100us / 255.0) / static_cast<double>(period_100us);
    const double got = measure_duty(h.edges, k, from, to);
    worst = std::max(worst, std::abs(got - duty[k] / 255.0));
    EXPECT_NEAR(got, want, 2e-4) << "valve " << k;  // the timer's 100 us grid, measured to a cycle
    EXPECT_NEAR(got, duty[k] / 255.0, 0.5 / period_100us + 2e-4) << "valve " << k;
  }
  // inlet rising edges one period apart
  std::vector<std::uint64_t> rises;
  bool prev = false;
  for (const auto& e : h.edges) {
    const bool v = e.porta & 1;
    if (v && !prev && e.cycle > from) rises.push_back(e.cycle);
    prev = v;
  }
  ASSERT_GE(rises.size(), 3u);
  EXPECT_NEAR((rises[2] - rises[1]) / kCyclesPerUs, period_us, 1.0);
  std::printf("[rig] PWM period %.0f ms: worst |duty on pins - commanded duty| = %.4f (%.2f %%), period measured %.3f ms\n",
              period_us / 1000, worst, 100 * worst, (rises[2] - rises[1]) / kCyclesPerUs / 1000);
}

TEST(RigFirmware, CommandedDutiesAppearOnThePins40ms) {
  SKIP_WITHOUT_EMULATOR();
  check_duties(400);
}

TEST(RigFirmware, CommandedDutiesAppearOnThePins20ms) {
  SKIP_WITHOUT_EMULATOR();
  check_duties(200);
}

TEST(RigFirmware, CrcErrorsAreRejectedAndCounted) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  h.run_us(500);
  ASSERT_TRUE(h.exchange(h.states(1, 0x0F)));
  for (int i = 0; i < 3; ++i) {
    auto bad = h.states(static_cast<std::uint8_t>(2 + i), 0xF0);
    bad[4 + (i % 2)] ^= 0x10;  // payload, then the first CRC byte
    EXPECT_FALSE(h.exchange(bad, 1000)) << "a corrupted frame was answered";
    EXPECT_EQ(h.emu.porta(), 0x0F) << "a corrupted frame reached the valves";
  }
  const auto r = h.exchange(h.states(5, 0x33));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status.crc_errors, 3);
  EXPECT_EQ(r->status.commands_ok, 2);
  EXPECT_EQ(r->status.seq_gaps, 1);  // 1 -> 5
  EXPECT_EQ(r->status.valves, 0x33);
}

TEST(RigFirmware, HeaderErrorsAndWrongDirectionFramesAreCounted) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  h.run_us(500);
  std::vector<std::uint8_t> junk = {0xA5, 0x31, 0x01, 0x00, 0xA5, 0x12, 0x03};  // version 3, DUTY of LEN 3
  h.emu.send(junk);
  for (std::uint8_t version : {std::uint8_t{1}, std::uint8_t{2}}) {  // statuses of either layout
    rig_status s{};
    s.version = version;
    std::vector<std::uint8_t> fake(RIG_MAX_FRAME);
    fake.resize(rig_encode_status(fake.data(), fake.size(), 0, &s));
    ASSERT_FALSE(fake.empty());
    EXPECT_FALSE(h.exchange(fake, 1000));
  }
  const rig_status c = h.counters(1);
  ASSERT_EQ(c.version, RIG_VERSION);
  EXPECT_EQ(c.frame_errors, 4);
  EXPECT_EQ(c.crc_errors, 0);
}

// Commands have one layout in versions 1 and 2: the host writes them as version 1 (so a
// version-1 firmware takes them), and this firmware takes both.
TEST(RigFirmware, CommandsOfEitherVersionAreTaken) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  h.run_us(500);
  const std::uint8_t bits[] = {0x66};
  for (std::uint8_t version : {std::uint8_t{1}, std::uint8_t{2}}) {
    const auto r = h.exchange(frame_as(version, RIG_T_STATES, version, bits));
    ASSERT_TRUE(r) << "version " << int{version};
    EXPECT_EQ(r->status.valves, 0x66);
    EXPECT_EQ(r->status.version, RIG_VERSION);
  }
  EXPECT_EQ(h.counters(3).commands_ok, 3);  // (a version-3 frame is refused: the test above)
}

// After a stall the host (or the USB adapter) can deliver commands back to back: each
// is answered by a 42-byte status while the next ones arrive at the line rate, so the
// receive ring must hold the burst (30 commands of 7 bytes here) until they are parsed.
TEST(RigFirmware, ABurstOfCommandsIsAnsweredWithoutOverrun) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  h.run_us(1000);
  std::vector<std::uint8_t> burst;
  for (int i = 0; i < 30; ++i) {
    const auto f = h.states(static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i));
    burst.insert(burst.end(), f.begin(), f.end());
  }
  h.emu.send(burst);
  h.run_us(30000);
  ASSERT_EQ(h.replies.size(), 30u);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(h.replies[i].seq, i);
  EXPECT_EQ(h.replies.back().status.frame_errors, 0);
  EXPECT_EQ(h.replies.back().status.crc_errors, 0);
  EXPECT_EQ(h.replies.back().status.commands_ok, 30);
}

TEST(RigFirmware, WatchdogVentsTheValvesAfter50ms) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  h.run_us(500);
  std::uint64_t last = 0;
  for (int i = 0; i < 20; ++i) {
    const auto r = h.exchange(h.states(static_cast<std::uint8_t>(i), 0x55));
    ASSERT_TRUE(r);
    last = r->sent_cycle + 7 * 10 * static_cast<std::uint64_t>(kCyclesPerUs);  // command fully received
    h.run_us(1000 - (h.emu.cycle() - r->sent_cycle) / kCyclesPerUs);
  }
  h.edges.clear();
  h.run_us(49000 - (h.emu.cycle() - last) / kCyclesPerUs);
  EXPECT_EQ(h.emu.porta(), 0x55) << "vented before the watchdog time";
  h.run_us(3000);
  ASSERT_EQ(h.emu.porta(), RIG_VENT_MASK);
  ASSERT_FALSE(h.edges.empty());
  const double vent_ms = (h.edges.back().cycle - last) / kCyclesPerUs / 1000;
  std::printf("[rig] watchdog vented %.3f ms after the last command\n", vent_ms);
  EXPECT_GE(vent_ms, 50.0);
  EXPECT_LE(vent_ms, 51.2);
  const auto r = h.exchange(h.states(20, 0x11));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status.watchdog_trips, 1);
  EXPECT_EQ(r->status.valves, 0x11);
  EXPECT_FALSE(r->status.flags & RIG_F_VENTED);
}

TEST(RigFirmware, WatchdogTimeIsConfigurableAndBadConfigsAreRefused) {
  SKIP_WITHOUT_EMULATOR();
  Harness h;
  h.run_us(500);
  const auto bad = h.exchange(h.config(0, 400, 1));  // 1 ms < RIG_WATCHDOG_MIN_MS
  ASSERT_TRUE(bad);
  EXPECT_TRUE(bad->status.flags & RIG_F_BAD_CONFIG);
  ASSERT_TRUE(h.exchange(h.config(1, 400, 10)));
  const auto r = h.exchange(h.states(2, 0x44));
  ASSERT_TRUE(r);
  const std::uint64_t t0 = r->sent_cycle;
  h.run_us(9000);
  EXPECT_EQ(h.emu.porta(), 0x44);
  h.run_us(2500);
  EXPECT_EQ(h.emu.porta(), RIG_VENT_MASK);
  const double vent_ms = (h.edges.back().cycle - t0) / kCyclesPerUs / 1000;
  EXPECT_GT(vent_ms, 10.0);
  EXPECT_LT(vent_ms, 11.2);
}

}  // namespace
}  // namespace pneuma::rig::testing
