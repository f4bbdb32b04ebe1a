// The frame codec shared by the firmware and the host (firmware/protocol/rig_protocol.c).
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <vector>

#include "rig_protocol.h"

namespace {

std::vector<rig_frame> parse_all(rig_parser& p, const std::vector<std::uint8_t>& bytes, std::vector<rig_event>* events = nullptr) {
  std::vector<rig_frame> frames;
  for (std::uint8_t b : bytes)
    for (rig_event e = rig_parser_feed(&p, b); e != RIG_EV_NONE; e = rig_parser_next(&p)) {
      if (events) events->push_back(e);
      if (e == RIG_EV_FRAME) frames.push_back(p.frame);
    }
  return frames;
}

std::vector<std::uint8_t> duty_frame(std::uint8_t seq, std::uint8_t base) {
  std::array<std::uint8_t, 8> d{};
  for (int k = 0; k < 8; ++k) d[k] = static_cast<std::uint8_t>(base + 17 * k);
  std::vector<std::uint8_t> f(RIG_MAX_FRAME);
  f.resize(rig_encode_duty(f.data(), f.size(), seq, d.data()));
  return f;
}

TEST(RigProtocol, Crc16CcittFalseCheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(rig_crc16(reinterpret_cast<const std::uint8_t*>(s), 9), 0x29B1);
  EXPECT_EQ(rig_crc16(nullptr, 0), 0xFFFF);
}

TEST(RigProtocol, StatesFrameBytes) {
  std::uint8_t f[RIG_MAX_FRAME];
  ASSERT_EQ(rig_encode_states(f, sizeof f, 0x42, 0xAA), 7u);
  EXPECT_EQ(f[0], 0xA5);
  EXPECT_EQ(f[1], 0x11);  // version 1, type STATES
  EXPECT_EQ(f[2], 1);
  EXPECT_EQ(f[3], 0x42);
  EXPECT_EQ(f[4], 0xAA);
  const std::uint16_t crc = rig_crc16(f + 1, 4);
  EXPECT_EQ(f[5], crc >> 8);
  EXPECT_EQ(f[6], crc & 0xFF);
}

TEST(RigProtocol, EncodeRefusesBadLengthsAndSmallBuffers) {
  std::uint8_t f[RIG_MAX_FRAME];
  const std::uint8_t p[8] = {};
  EXPECT_EQ(rig_encode(f, sizeof f, RIG_T_DUTY, 0, p, 7), 0u);
  EXPECT_EQ(rig_encode(f, sizeof f, 0x7, 0, p, 1), 0u);
  EXPECT_EQ(rig_encode(f, 13, RIG_T_DUTY, 0, p, 8), 0u);
  EXPECT_EQ(rig_encode(f, 14, RIG_T_DUTY, 0, p, 8), 14u);
}

TEST(RigProtocol, StatusRoundTripsEveryField) {
  rig_status s{};
  s.flags = RIG_F_VENTED | RIG_F_RESET;
  s.valves = 0x5A;
  s.commands_ok = 0x1234;
  s.crc_errors = 0xBEEF;
  s.frame_errors = 7;
  s.watchdog_trips = 0x0102;
  s.seq_gaps = 0xFFFF;
  for (int k = 0; k < 8; ++k) s.adc[k] = static_cast<std::uint16_t>(1023 - 100 * k);
  std::vector<std::uint8_t> f(RIG_MAX_FRAME);
  f.resize(rig_encode_status(f.data(), f.size(), 200, &s));
  ASSERT_EQ(f.size(), 34u);
  rig_parser p;
  rig_parser_init(&p);
  const auto frames = parse_all(p, f);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 200);
  rig_status d{};
  ASSERT_EQ(rig_decode_status(&frames[0], &d), 0);
  EXPECT_EQ(std::memcmp(&s, &d, sizeof s), 0);
  rig_config c{};
  EXPECT_EQ(rig_decode_config(&frames[0], &c), -1);
}

TEST(RigProtocol, EverySingleBitErrorIsRejectedAndTheNextFrameStillArrives) {
  const auto good = duty_frame(9, 3);
  const auto next = duty_frame(10, 50);
  for (std::size_t bit = 0; bit < good.size() * 8; ++bit) {
    auto bad = good;
    bad[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    bad.insert(bad.end(), next.begin(), next.end());
    rig_parser p;
    rig_parser_init(&p);
    std::vector<rig_event> ev;
    const auto frames = parse_all(p, bad, &ev);
    ASSERT_EQ(frames.size(), 1u) << "bit " << bit;
    EXPECT_EQ(frames[0].seq, 10) << "bit " << bit;
    EXPECT_EQ(frames[0].payload[1], 50 + 17);
    if (bit >= 8) {  // bit < 8 hits the SOF: those bytes are skipped
      EXPECT_GE(p.crc_errors + p.header_errors, 1u) << "bit " << bit;
    }
  }
}

TEST(RigProtocol, TruncatedFrameDoesNotSwallowTheFollowingOne) {
  auto bytes = duty_frame(1, 0);
  bytes.resize(9);  // a frame cut by a reconnect
  const auto full = duty_frame(2, 0xA5);  // payload full of false start bytes
  bytes.insert(bytes.end(), full.begin(), full.end());
  rig_parser p;
  rig_parser_init(&p);
  std::vector<rig_event> ev;
  const auto frames = parse_all(p, bytes, &ev);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 2);
  EXPECT_EQ(frames[0].payload[0], 0xA5);
  EXPECT_EQ(p.crc_errors, 1u);
}

TEST(RigProtocol, HeaderErrorsAndSkippedBytes) {
  std::vector<std::uint8_t> bytes = {0x00, 0x13, 0x37};                     // 3 skipped
  bytes.insert(bytes.end(), {0xA5, 0x21, 0x01});                            // version 2
  bytes.insert(bytes.end(), {0xA5, 0x17, 0x01});                            // unknown type 7
  bytes.insert(bytes.end(), {0xA5, 0x12, 0x07});                            // DUTY with LEN 7
  const auto good = duty_frame(77, 1);
  bytes.insert(bytes.end(), good.begin(), good.end());
  rig_parser p;
  rig_parser_init(&p);
  const auto frames = parse_all(p, bytes);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 77);
  EXPECT_EQ(p.header_errors, 3u);
  EXPECT_EQ(p.skipped, 3u + 2u * 3u);  // the bytes after each refused SOF
  EXPECT_EQ(p.frames, 1u);
}

TEST(RigProtocol, BackToBackFramesAllArrive) {
  std::vector<std::uint8_t> bytes;
  for (int i = 0; i < 300; ++i) {
    std::uint8_t f[RIG_MAX_FRAME];
    const std::size_t n = rig_encode_states(f, sizeof f, static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i * 7));
    bytes.insert(bytes.end(), f, f + n);
  }
  rig_parser p;
  rig_parser_init(&p);
  const auto frames = parse_all(p, bytes);
  ASSERT_EQ(frames.size(), 300u);
  for (int i = 0; i < 300; ++i) {
    EXPECT_EQ(frames[i].seq, static_cast<std::uint8_t>(i));
    EXPECT_EQ(frames[i].payload[0], static_cast<std::uint8_t>(i * 7));
  }
  EXPECT_EQ(p.skipped + p.crc_errors + p.header_errors, 0u);
}

}  // namespace
