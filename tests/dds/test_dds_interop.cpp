// Interop with a second DDS vendor, as ROS 2 does between its middlewares: tests/dds/
// cyclone_peer.c (Cyclone DDS, C API, type support from the same IDL by idlc) takes
// pneuma's sensor_msgs/JointState on rt/wrist/joint_states and answers with a
// std_msgs/Float64MultiArray on rt/peer/array that echoes the positions it got. UDP on
// 127.0.0.1, unicast discovery, no multicast. The waits only bound how long discovery and
// delivery may take on a loaded machine; what is asserted is values, bit for bit.
#include <gtest/gtest.h>

#include <string>

#include "dds_test_support.hpp"
#include "pneuma/testing/block_harness.hpp"

namespace {

using pneuma::BlockHarness;
namespace t = pneuma::dds::testing;

TEST(DdsInterop, CycloneTakesJointStateAndAnswersWithFloat64MultiArray) {
  const std::string dir = t::temp_dir("interop");
  const std::string domain = "21";
  const pid_t peer =
      t::spawn({PNEUMA_CYCLONE_PEER, "echo", domain, "rt/wrist/joint_states", "rt/peer/array", "20"}, dir + "/peer.out");
  const t::Reaper reap(peer);
  BlockHarness pub("dds.publish", {{"message", "joint_state"},
                                   {"topic", "/wrist/joint_states"},
                                   {"size", "2"},
                                   {"joints", "wrist_x, wrist_y"},
                                   {"transport", "udp"},
                                   {"domain", domain}});
  BlockHarness sub("dds.subscribe", {{"message", "float64_array"},
                                     {"topic", "/peer/array"},
                                     {"size", "3"},
                                     {"transport", "udp"},
                                     {"domain", domain},
                                     {"stale", "0"}});
  const double p0 = 0.1 + 0.2, p1 = -1.0 / 3.0;  // not short decimals: the text must carry every bit
  pub.fix("position", {p0, p1});
  bool answered = false;
  for (int i = 0; i < 15000 && !answered; ++i) {  // 15 s of 1 ms ticks at most
    pub.tick();
    sub.tick();
    answered = sub.output("received") > 0;
    t::sleep_ms(1);
  }
  ASSERT_TRUE(answered) << "no Float64MultiArray from Cyclone DDS; peer said:\n" << t::read_file(dir + "/peer.out");
  const auto y = sub.outputs("y");
  EXPECT_EQ(y[0], p0);
  EXPECT_EQ(y[1], p1);
  EXPECT_GT(y[2], 42.0);  // 42 + the JointStates it had taken
  EXPECT_EQ(sub.output("bad_size"), 0);

  EXPECT_EQ(t::wait_exit(peer, 60), 0);
  const std::string out = t::read_file(dir + "/peer.out");
  // %.17g of 0.30000000000000004 and -0.33333333333333331: the same doubles.
  EXPECT_NE(out.find("names=wrist_x,wrist_y position=0.30000000000000004,-0.33333333333333331"), std::string::npos)
      << out.substr(0, 2000);
  // The stamp of a sample is its tick's time: whole milliseconds.
  const auto at = out.find("joint_state stamp=");
  ASSERT_NE(at, std::string::npos);
  const std::string stamp = out.substr(at + 18, out.find(' ', at + 18) - at - 18);
  EXPECT_EQ(stamp.substr(stamp.size() - 6), "000000") << stamp;
}

}  // namespace
