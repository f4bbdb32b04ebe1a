// The frame codec shared by the firmware and the host (firmware/protocol/rig_protocol.c).
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <vector>

#include "frame_util.hpp"
#include "rig_protocol.h"

namespace {

using pneuma::rig::testing::frame_as;

// Feeds bytes to a freshly initialised parser p.
std::vector<rig_frame> parse_all(rig_parser& p, const std::vector<std::uint8_t>& bytes, std::vector<rig_event>* events = nullptr) {
  rig_parser_init(&p);
  std::vector<rig_frame> frames;
  for (std::uint8_t b : bytes)
    for (rig_event e = rig_parser_feed(&p, b); e != RIG_EV_NONE; e = rig_parser_next(&p)) {
      if (events) events->push_back(e);
      if (e == RIG_EV_FRAME) frames.push_back(p.frame);
    }
  return frames;
}

std::vector<std::uint8_t> concat(std::initializer_list<std::vector<std::uint8_t>> parts) {
  std::vector<std::uint8_t> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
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

void expect_same_status(const rig_status& a, const rig_status& b) {
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.flags, b.flags);
  EXPECT_EQ(a.valves, b.valves);
  EXPECT_EQ(a.commands_ok, b.commands_ok);
  EXPECT_EQ(a.crc_errors, b.crc_errors);
  EXPECT_EQ(a.frame_errors, b.frame_errors);
  EXPECT_EQ(a.watchdog_trips, b.watchdog_trips);
  EXPECT_EQ(a.seq_gaps, b.seq_gaps);
  for (unsigned k = 0; k < RIG_ADC_CHANNELS; ++k) EXPECT_EQ(a.adc[k], b.adc[k]) << "ADC" << k;
}

rig_status sample_status(std::uint8_t version) {
  rig_status s{};
  s.version = version;
  s.flags = RIG_F_VENTED | RIG_F_RESET;
  s.valves = 0x5A;
  s.commands_ok = 0x1234;
  s.crc_errors = 0xBEEF;
  s.frame_errors = 7;
  s.watchdog_trips = 0x0102;
  s.seq_gaps = 0xFFFF;
  for (unsigned k = 0; k < RIG_ADC_CHANNELS; ++k) s.adc[k] = static_cast<std::uint16_t>(1023 - 77 * k);
  return s;
}

std::vector<std::uint8_t> status_frame(std::uint8_t seq, const rig_status& s) {
  std::vector<std::uint8_t> f(RIG_MAX_FRAME);
  f.resize(rig_encode_status(f.data(), f.size(), seq, &s));
  return f;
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

TEST(RigProtocol, CommandsAreWrittenAsVersion1) {
  std::uint8_t f[RIG_MAX_FRAME];
  const std::uint8_t d[8] = {};
  ASSERT_EQ(rig_encode_duty(f, sizeof f, 0, d), 14u);
  EXPECT_EQ(f[1], 0x12);
  const rig_config c{400, 50};
  ASSERT_EQ(rig_encode_config(f, sizeof f, 0, &c), 10u);
  EXPECT_EQ(f[1], 0x13);
}

TEST(RigProtocol, VersionTable) {
  EXPECT_EQ(rig_payload_len(1, RIG_T_STATUS), 28);
  EXPECT_EQ(rig_payload_len(2, RIG_T_STATUS), 36);
  for (std::uint8_t v : {std::uint8_t{1}, std::uint8_t{2}}) {
    EXPECT_EQ(rig_payload_len(v, RIG_T_STATES), 1);
    EXPECT_EQ(rig_payload_len(v, RIG_T_DUTY), 8);
    EXPECT_EQ(rig_payload_len(v, RIG_T_CONFIG), 4);
    EXPECT_EQ(rig_payload_len(v, 0x7), -1);
  }
  for (std::uint8_t v : {std::uint8_t{0}, std::uint8_t{3}, std::uint8_t{15}})
    EXPECT_EQ(rig_payload_len(v, RIG_T_STATES), -1);
  EXPECT_EQ(rig_layout_version(RIG_T_STATES, 1), 1);
  EXPECT_EQ(rig_layout_version(RIG_T_STATUS, 28), 1);
  EXPECT_EQ(rig_layout_version(RIG_T_STATUS, 36), 2);
  EXPECT_EQ(rig_layout_version(RIG_T_STATUS, 30), 0);
}

TEST(RigProtocol, Version2StatusRoundTripsEveryField) {
  const rig_status s = sample_status(2);
  const auto f = status_frame(200, s);
  ASSERT_EQ(f.size(), 42u);
  EXPECT_EQ(f[1], 0x28);
  EXPECT_EQ(f[2], 36);
  for (unsigned k = 0; k < RIG_PRESSURES; ++k) {  // ADC8..11 after the version-1 fields
    EXPECT_EQ(f[RIG_HEADER + 28 + 2 * k], s.adc[8 + k] >> 8);
    EXPECT_EQ(f[RIG_HEADER + 29 + 2 * k], s.adc[8 + k] & 0xFF);
  }
  rig_parser p;
  const auto frames = parse_all(p, f);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 200);
  EXPECT_EQ(frames[0].version, 2);
  rig_status d{};
  ASSERT_EQ(rig_decode_status(&frames[0], &d), 0);
  expect_same_status(s, d);
  rig_config c{};
  EXPECT_EQ(rig_decode_config(&frames[0], &c), -1);
}

// A version-1 firmware's status, byte for byte as the version-1 codec wrote it (the
// layout of docs/RIG_PROTOCOL.md, built here by hand), still decodes: ADC0..7, version 1,
// no ADC8..11.
TEST(RigProtocol, Version1StatusIsStillDecoded) {
  const rig_status s = sample_status(1);
  std::vector<std::uint8_t> payload = {s.flags, s.valves, 0x12, 0x34, 0xBE, 0xEF, 0x00, 0x07, 0x01, 0x02, 0xFF, 0xFF};
  for (unsigned k = 0; k < 8; ++k) {
    payload.push_back(static_cast<std::uint8_t>(s.adc[k] >> 8));
    payload.push_back(static_cast<std::uint8_t>(s.adc[k] & 0xFF));
  }
  const auto v1 = frame_as(1, RIG_T_STATUS, 9, payload);
  EXPECT_EQ(status_frame(9, s), v1) << "the version-1 encoding changed";
  rig_parser p;
  const auto frames = parse_all(p, v1);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].version, 1);
  rig_status d{};
  d.adc[9] = 555;  // must be cleared
  ASSERT_EQ(rig_decode_status(&frames[0], &d), 0);
  rig_status want = s;
  for (unsigned k = 8; k < RIG_ADC_CHANNELS; ++k) want.adc[k] = 0;
  expect_same_status(want, d);
}

TEST(RigProtocol, StatusLengthMustMatchItsVersion) {
  const rig_status s1 = sample_status(1), s2 = sample_status(2);
  auto v1 = status_frame(1, s1), v2 = status_frame(2, s2);
  std::vector<std::uint8_t> p1(v1.begin() + RIG_HEADER, v1.end() - 2), p2(v2.begin() + RIG_HEADER, v2.end() - 2);
  const auto bytes = concat({frame_as(2, RIG_T_STATUS, 3, p1),  // version 2 with 28 bytes
                             frame_as(1, RIG_T_STATUS, 4, p2),  // version 1 with 36 bytes
                             frame_as(3, RIG_T_STATUS, 5, p2),  // a version this codec does not know
                             v1, v2});
  rig_parser p;
  const auto frames = parse_all(p, bytes);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].seq, 1);
  EXPECT_EQ(frames[1].seq, 2);
  EXPECT_EQ(p.header_errors, 3u);
  rig_frame wrong = frames[1];
  wrong.version = 1;  // a 36-byte payload claimed as version 1
  rig_status d{};
  EXPECT_EQ(rig_decode_status(&wrong, &d), -1);
  rig_status bad = s2;
  bad.version = 3;
  std::uint8_t out[RIG_MAX_FRAME];
  EXPECT_EQ(rig_encode_status(out, sizeof out, 0, &bad), 0u);
  bad.version = 0;
  EXPECT_EQ(rig_encode_status(out, sizeof out, 0, &bad), 0u);
}

// Each single-bit error of a frame, followed by a good frame: the bad one is dropped and
// counted, the good one arrives. For a command and for the statuses of both versions.
void check_every_single_bit_error(const std::vector<std::uint8_t>& good, const std::vector<std::uint8_t>& next) {
  rig_parser q;
  const auto want = parse_all(q, next);
  ASSERT_EQ(want.size(), 1u);
  for (std::size_t bit = 0; bit < good.size() * 8; ++bit) {
    auto bad = good;
    bad[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    bad.insert(bad.end(), next.begin(), next.end());
    rig_parser p;
    std::vector<rig_event> ev;
    const auto frames = parse_all(p, bad, &ev);
    ASSERT_EQ(frames.size(), 1u) << "bit " << bit;
    EXPECT_EQ(frames[0].seq, want[0].seq) << "bit " << bit;
    EXPECT_EQ(frames[0].version, want[0].version) << "bit " << bit;
    EXPECT_EQ(std::memcmp(frames[0].payload, want[0].payload, want[0].len), 0) << "bit " << bit;
    if (bit >= 8) {  // bit < 8 hits the SOF: those bytes are skipped
      EXPECT_GE(p.crc_errors + p.header_errors, 1u) << "bit " << bit;
    }
  }
}

TEST(RigProtocol, EverySingleBitErrorIsRejectedAndTheNextFrameStillArrives) {
  check_every_single_bit_error(duty_frame(9, 3), duty_frame(10, 50));
}

TEST(RigProtocol, EverySingleBitErrorOfAVersion2StatusIsRejected) {
  check_every_single_bit_error(status_frame(9, sample_status(2)), status_frame(10, sample_status(2)));
  check_every_single_bit_error(status_frame(9, sample_status(2)), status_frame(10, sample_status(1)));
}

TEST(RigProtocol, EverySingleBitErrorOfAVersion1StatusIsRejected) {
  check_every_single_bit_error(status_frame(9, sample_status(1)), status_frame(10, sample_status(1)));
  check_every_single_bit_error(status_frame(9, sample_status(1)), status_frame(10, sample_status(2)));
}

TEST(RigProtocol, TruncatedFrameDoesNotSwallowTheFollowingOne) {
  auto bytes = duty_frame(1, 0);
  bytes.resize(9);  // a frame cut by a reconnect
  const auto full = duty_frame(2, 0xA5);  // payload full of false start bytes
  bytes.insert(bytes.end(), full.begin(), full.end());
  rig_parser p;
  std::vector<rig_event> ev;
  const auto frames = parse_all(p, bytes, &ev);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 2);
  EXPECT_EQ(frames[0].payload[0], 0xA5);
  EXPECT_EQ(p.crc_errors, 1u);
}

TEST(RigProtocol, HeaderErrorsAndSkippedBytes) {
  const auto bytes = concat({{0x00, 0x13, 0x37},  // 3 skipped
                             {0xA5, 0x31, 0x01},  // version 3
                             {0xA5, 0x17, 0x01},  // unknown type 7
                             {0xA5, 0x12, 0x07},  // DUTY with LEN 7
                             duty_frame(77, 1)});
  rig_parser p;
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
  const auto frames = parse_all(p, bytes);
  ASSERT_EQ(frames.size(), 300u);
  for (int i = 0; i < 300; ++i) {
    EXPECT_EQ(frames[i].seq, static_cast<std::uint8_t>(i));
    EXPECT_EQ(frames[i].payload[0], static_cast<std::uint8_t>(i * 7));
  }
  EXPECT_EQ(p.skipped + p.crc_errors + p.header_errors, 0u);
}

}  // namespace
