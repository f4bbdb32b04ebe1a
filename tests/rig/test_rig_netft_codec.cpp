// The RDT codec of rig.ati_netft (netft_rdt.cpp).
#include <gtest/gtest.h>

#include "rig/netft_link.hpp"

namespace pneuma::rig {
namespace {

TEST(RigNetFtCodec, RequestIsBigEndian) {
  std::uint8_t r[8];
  rdt_request(r, 0x0042, 0x01020304);
  const std::uint8_t want[8] = {0x12, 0x34, 0x00, 0x42, 0x01, 0x02, 0x03, 0x04};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(r[i], want[i]) << i;
}

TEST(RigNetFtCodec, RecordScalesSignedCounts) {
  std::uint8_t d[36] = {0, 0, 1, 0,  0, 0, 0, 9,  0x80, 0, 0, 0};
  const std::int32_t counts[6] = {1000000, -2500000, 123, -1, 2000000, -1000000};
  for (int i = 0; i < 6; ++i)
    for (int b = 0; b < 4; ++b) d[12 + 4 * i + b] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(counts[i]) >> (24 - 8 * b));
  NetFtOptions o;
  o.counts_per_force = 1e6;
  o.counts_per_torque = 2e6;
  FtSample s;
  ASSERT_TRUE(rdt_record(d, 36, o, s));
  EXPECT_EQ(s.rdt_sequence, 256u);
  EXPECT_EQ(s.status, 0x80000000u);
  EXPECT_DOUBLE_EQ(s.wrench[0], 1.0);
  EXPECT_DOUBLE_EQ(s.wrench[1], -2.5);
  EXPECT_DOUBLE_EQ(s.wrench[2], 123e-6);
  EXPECT_DOUBLE_EQ(s.wrench[3], -0.5e-6);
  EXPECT_DOUBLE_EQ(s.wrench[4], 1.0);
  EXPECT_DOUBLE_EQ(s.wrench[5], -0.5);
  EXPECT_FALSE(rdt_record(d, 35, o, s));
  EXPECT_FALSE(rdt_record(d, 37, o, s));
}

}  // namespace
}  // namespace pneuma::rig
