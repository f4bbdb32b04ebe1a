// Interop with a second DDS vendor, as ROS 2 does between its middlewares, through
// tests/dds/cyclone_peer.c (Cyclone DDS, C API, type support from the same IDL by idlc):
//  - it takes pneuma's sensor_msgs/JointState on rt/wrist/joint_states and answers with a
//    std_msgs/Float64MultiArray on rt/peer/array that echoes the positions it got;
//  - a transient-local reader that discovers a lockstep publisher only after its first
//    ticks (the peer is stopped meanwhile) still takes every tick, in order;
//  - it sees the graph as ROS 2 tools do: the participant's USER_DATA and, on
//    ros_discovery_info, the graph's node with the GIDs of its readers and writers.
// UDP on 127.0.0.1, unicast discovery, no multicast. The waits only bound how long
// discovery and delivery may take on a loaded machine; what is asserted is values, bit
// for bit, and identities.
#include <gtest/gtest.h>

#include <signal.h>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dds/participant.hpp"
#include "dds/writer.hpp"

#include "dds_test_support.hpp"
#include "pneuma/testing/block_harness.hpp"

namespace {

using pneuma::BlockHarness;
namespace t = pneuma::dds::testing;

TEST(DdsInterop, CycloneTakesJointStateAndAnswersWithFloat64MultiArray) {
  const std::string dir = t::temp_dir("interop");
  const std::string domain = "21";
  const pid_t peer = t::spawn({PNEUMA_CYCLONE_PEER, "echo", domain, "rt/wrist/joint_states", "rt/peer/array", "20"},
                              dir + "/peer.out");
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

TEST(DdsInterop, ALockstepPublisherDeliversEveryTickToACycloneReaderThatDiscoversItLate) {
  const std::string dir = t::temp_dir("late_reader");
  const std::string domain = "34", topic = "rt/late/joint_states";
  const int ticks = 200;
  const pid_t peer = t::spawn(
      {PNEUMA_CYCLONE_PEER, "take", domain, topic, std::to_string(ticks), "120", "transient_local"}, dir + "/peer.out");
  const t::Reaper reap(peer);
  pneuma::dds::ParticipantOptions po;
  po.domain = 34;
  po.transport = pneuma::dds::Transport::udp;
  // The links of a lockstep dds.publish (the block's wait for its readers: test_dds_blocks).
  pneuma::dds::EndpointOptions o;
  o.participant.domain = 34;
  o.participant.transport = pneuma::dds::Transport::udp;
  o.topic = topic;
  o.layout.message = pneuma::dds::Message::joint_state;
  o.qos.lockstep = true;
  // This process knows the peer's reader before its writer exists ...
  const auto participant = pneuma::dds::Participant::get(o.participant);
  for (int i = 0; i < 3000 && participant->discovered_readers(topic).transient_local == 0; ++i) t::sleep_ms(10);
  ASSERT_EQ(participant->discovered_readers(topic).transient_local, 1) << t::read_file(dir + "/peer.out");
  // ... and the peer cannot learn of the writer before the first ticks are written.
  ASSERT_EQ(kill(peer, SIGSTOP), 0);
  pneuma::dds::Writer writer(o);
  for (int i = 0; i < 3000 && writer.matched_readers().transient_local == 0; ++i) t::sleep_ms(10);
  ASSERT_EQ(writer.matched_readers().transient_local, 1);
  auto put = [&](int n) {
    pneuma::dds::Sample* s = writer.slot();
    for (int i = 0; i < 6000 && s == nullptr; ++i) {  // a full ring: the readers have not acknowledged yet
      t::sleep_ms(10);
      s = writer.slot();
    }
    ASSERT_NE(s, nullptr) << "tick " << n;
    s->stamp_ns = n * 1000000LL;
    s->count = 1;
    s->v[0] = n;
    writer.put();
  };
  for (int n = 0; n < 50; ++n) put(n);  // fewer than the ring holds
  ASSERT_EQ(kill(peer, SIGCONT), 0);
  for (int n = 50; n < ticks; ++n) put(n);
  writer.stop();
  EXPECT_EQ(writer.write_errors(), 0);
  EXPECT_EQ(t::wait_exit(peer, 120), 0) << t::read_file(dir + "/peer.out").substr(0, 2000);
  std::istringstream out(t::read_file(dir + "/peer.out"));
  std::string line;
  int n = 0;
  while (std::getline(out, line)) {
    if (line.rfind("joint_state ", 0) != 0) continue;
    char want[96];
    std::snprintf(want, sizeof want, "joint_state stamp=0.%09d names=joint0 position=%d", n * 1000000, n);
    ASSERT_EQ(line, want) << "sample " << n;
    ++n;
  }
  EXPECT_EQ(n, ticks);
}

// cyclone_peer graph's lines: "KIND GUID key=value ..." → key → value ("guid" for the second word).
std::vector<std::map<std::string, std::string>> lines_of(const std::string& text, const std::string& kind) {
  std::vector<std::map<std::string, std::string>> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string w;
    words >> w;
    if (w != kind) continue;
    std::map<std::string, std::string> m;
    std::string prev;
    while (words >> w) {
      const auto eq = w.find('=');
      if (eq != std::string::npos)
        m[prev = w.substr(0, eq)] = w.substr(eq + 1);
      else if (prev.empty())
        m["guid"] = w;
      else
        m[prev] += " " + w;  // "node=/wrist plant": namespace, then name
    }
    out.push_back(m);
  }
  return out;
}

std::set<std::string> split_commas(const std::string& s) {
  std::set<std::string> out;
  std::istringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.insert(item);
  return out;
}

TEST(DdsInterop, TheGraphIsARos2NodeOnRosDiscoveryInfo) {
  const std::string dir = t::temp_dir("ros_graph");
  const std::string domain = "35";
  const pid_t peer =
      t::spawn({PNEUMA_CYCLONE_PEER, "graph", domain, "/wrist", "plant", "1", "1", "60"}, dir + "/peer.out");
  const t::Reaper reap(peer);
  // The peer stops at the first sample that lists /wrist/plant with one reader and one
  // writer: the node of the endpoints made last, so that the sample lists them all.
  const BlockHarness::Params udp = {{"transport", "udp"}, {"domain", domain}};
  auto with_udp = [&](BlockHarness::Params p) {
    p.insert(udp.begin(), udp.end());
    return p;
  };
  BlockHarness pub(
      "dds.publish",
      with_udp(
          {{"message", "joint_state"}, {"topic", "/wrist/joint_states"}, {"size", "1"}, {"node", "/wrist/plant"}}));
  BlockHarness sub("dds.subscribe", with_udp({{"message", "float64_array"},
                                              {"topic", "/wrist/valves"},
                                              {"size", "8"},
                                              {"node", "/wrist/plant"},
                                              {"stale", "0"}}));
  BlockHarness status(
      "dds.publish",
      with_udp({{"message", "float64_array"}, {"topic", "/status"}, {"size", "1"}, {"node", "monitor"}}));
  pub.fix("position", 0.0);
  status.fix("u", 0.0);
  status.tick();  // the endpoints exist from the first step on
  pub.tick();
  sub.tick();
  const int code = t::wait_exit(peer, 90);
  const std::string out = t::read_file(dir + "/peer.out");
  ASSERT_EQ(code, 0) << "the peer did not see node /wrist/plant on ros_discovery_info:\n" << out.substr(0, 4000);

  const auto participants = lines_of(out, "participant");
  ASSERT_EQ(participants.size(), 1u) << out;
  const std::string gid = participants[0].at("guid");
  EXPECT_EQ(participants[0].at("user_data"), "enclave=/;");
  std::map<std::string, std::string> writer_of, reader_of;  // topic → GUID
  for (const auto& w : lines_of(out, "writer")) {
    EXPECT_EQ(w.at("participant"), gid);
    writer_of[w.at("topic")] = w.at("guid");
  }
  for (const auto& r : lines_of(out, "reader")) {
    EXPECT_EQ(r.at("participant"), gid);
    reader_of[r.at("topic")] = r.at("guid");
  }
  ASSERT_EQ(writer_of.count("rt/wrist/joint_states"), 1u) << out;
  ASSERT_EQ(writer_of.count("rt/status"), 1u) << out;
  ASSERT_EQ(writer_of.count("ros_discovery_info"), 1u) << out;
  ASSERT_EQ(reader_of.count("rt/wrist/valves"), 1u) << out;

  // The newest ros_discovery_info the peer printed lists both nodes, the info writer in none.
  std::map<std::string, std::map<std::string, std::string>> node;  // "/wrist plant" → its line
  for (const auto& i : lines_of(out, "info")) {
    EXPECT_EQ(i.at("gid"), gid);
    node[i.at("node")] = i;
  }
  ASSERT_EQ(node.count("/wrist plant"), 1u) << out;
  EXPECT_EQ(split_commas(node["/wrist plant"]["writers"]), std::set<std::string>{writer_of["rt/wrist/joint_states"]});
  EXPECT_EQ(split_commas(node["/wrist plant"]["readers"]), std::set<std::string>{reader_of["rt/wrist/valves"]});
  ASSERT_EQ(node.count("/ monitor"), 1u) << out;
  EXPECT_EQ(split_commas(node["/ monitor"]["writers"]), std::set<std::string>{writer_of["rt/status"]});
  EXPECT_TRUE(split_commas(node["/ monitor"]["readers"]).empty());
}

}  // namespace
