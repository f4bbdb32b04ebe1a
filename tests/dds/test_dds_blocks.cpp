// dds.publish → dds.subscribe in one process over shared memory and UDP on 127.0.0.1: each
// message type arrives with its values and stamp, bits exact; drops, refused sizes, the
// stale-data fault and the lockstep stamp check are counted in steps, not wall time
// (the waits below only bound how long delivery may take on a loaded machine).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "dds/codec.hpp"
#include "dds/options.hpp"
#include "dds/qos.hpp"
#include "dds/reader.hpp"
#include "dds/reception_gate.hpp"
#include "dds/writer.hpp"
#include "dds_test_support.hpp"
#include "pneuma/testing/block_harness.hpp"

namespace {

using pneuma::BlockHarness;
using pneuma::dds::testing::sleep_ms;
using Params = BlockHarness::Params;

Params with(Params p, const std::string& domain, const std::string& transport = "shm") {
  p.insert({"domain", domain});
  p.insert({"transport", transport});
  return p;
}

// Ticks the publisher and the subscriber until the subscriber has a sample (10 s at most).
bool exchange(BlockHarness& pub, BlockHarness& sub) {
  for (int i = 0; i < 1000; ++i) {
    pub.tick();
    sub.tick();
    if (sub.output("fresh") != 0) return true;
    sleep_ms(10);
  }
  return false;
}

TEST(DdsNames, RosTopicsGetTheRtPrefix) {
  std::string why;
  EXPECT_EQ(pneuma::dds::dds_topic_name("/wrist/joint_states", &why), "rt/wrist/joint_states");
  EXPECT_EQ(pneuma::dds::dds_topic_name("chatter", &why), "rt/chatter");
  for (const char* bad : {"", "/", "a//b", "a/", "2a", "a/1b", "a-b", "a b"}) {
    EXPECT_EQ(pneuma::dds::dds_topic_name(bad, &why), "") << bad;
    EXPECT_FALSE(why.empty()) << bad;
  }
  EXPECT_STREQ(pneuma::dds::wire_type_name(pneuma::dds::Message::joint_state), "sensor_msgs::msg::dds_::JointState_");
  EXPECT_STREQ(pneuma::dds::wire_type_name(pneuma::dds::Message::wrench_stamped),
               "geometry_msgs::msg::dds_::WrenchStamped_");
  EXPECT_STREQ(pneuma::dds::wire_type_name(pneuma::dds::Message::float64_array),
               "std_msgs::msg::dds_::Float64MultiArray_");
}

TEST(DdsBlocks, JointStateWithVelocityAndEffortOverSharedMemory) {
  const Params js = {
      {"message", "joint_state"}, {"topic", "/t/js"}, {"size", "2"}, {"velocity", "true"}, {"effort", "true"}};
  BlockHarness pub("dds.publish", with(js, "11"));
  Params sp = with(js, "11");
  sp.insert({"stale", "0"});
  BlockHarness sub("dds.subscribe", sp);
  pub.fix("position", {0.1, -1.0 / 3.0}).fix("velocity", {2.5, 1e-300}).fix("effort", {-7.0, 3.141592653589793});
  ASSERT_TRUE(exchange(pub, sub));
  EXPECT_EQ(sub.outputs("position"), (std::vector<double>{0.1, -1.0 / 3.0}));
  EXPECT_EQ(sub.outputs("velocity"), (std::vector<double>{2.5, 1e-300}));
  EXPECT_EQ(sub.outputs("effort"), (std::vector<double>{-7.0, 3.141592653589793}));
  // The stamp is the publisher's tick time: a whole number of milliseconds here.
  const double stamp = sub.output("stamp");
  EXPECT_EQ(stamp, std::round(stamp * 1000) / 1000);
  EXPECT_LE(stamp, pub.now().t);
  EXPECT_EQ(sub.output("bad_size"), 0);
  EXPECT_EQ(sub.output("age"), 0);
}

TEST(DdsBlocks, WrenchStampedAndBoolArrayOverUdpLoopback) {
  const Params w = {{"message", "wrench_stamped"}, {"topic", "/t/wrench"}, {"frame_id", "ft_sensor"}};
  BlockHarness pub("dds.publish", with(w, "12", "udp"));
  Params sp = with(w, "12", "udp");
  sp.insert({"stale", "0"});
  BlockHarness sub("dds.subscribe", sp);
  pub.fix("wrench", {1, -2, 3.5, 0.25, -0.125, 6e5});
  ASSERT_TRUE(exchange(pub, sub));
  EXPECT_EQ(sub.outputs("wrench"), (std::vector<double>{1, -2, 3.5, 0.25, -0.125, 6e5}));

  const Params b = {{"message", "float64_array"}, {"topic", "/t/valves"}, {"size", "4"}, {"element", "bool"}};
  BlockHarness bpub("dds.publish", with(b, "12", "udp"));
  Params bsp = with(b, "12", "udp");
  bsp.insert({"stale", "0"});
  BlockHarness bsub("dds.subscribe", bsp);
  bpub.fix("u", "[true, false, false, true]");
  ASSERT_TRUE(exchange(bpub, bsub));
  EXPECT_EQ(bsub.outputs("y"), (std::vector<double>{1, 0, 0, 1}));
  EXPECT_EQ(bsub.output("stamp"), 0.0);  // Float64MultiArray has no header
}

TEST(DdsBlocks, WrongSizeIsRefusedAndCounted) {
  BlockHarness pub("dds.publish", with({{"message", "float64_array"}, {"topic", "/t/size"}, {"size", "3"}}, "13"));
  BlockHarness sub("dds.subscribe",
                   with({{"message", "float64_array"}, {"topic", "/t/size"}, {"size", "2"}, {"stale", "0"}}, "13"));
  pub.fix("u", {1, 2, 3});
  for (int i = 0; i < 1000 && sub.output("bad_size") == 0; ++i) {
    pub.tick();
    sub.tick();
    sleep_ms(10);
  }
  EXPECT_GT(sub.output("bad_size"), 0);
  EXPECT_EQ(sub.output("received"), 0);
  EXPECT_EQ(sub.outputs("y"), (std::vector<double>{0, 0}));
}

TEST(DdsLinks, AFullRingIsACountedDrop) {
  // The links without the blocks, to see the reader's counters while nothing pops: 10
  // samples into a ring of 2 keep the first two (the producer cannot evict), 8 are drops,
  // none is lost on the (reliable, deep) wire.
  pneuma::dds::EndpointOptions o;
  o.participant.domain = 14;
  o.topic = "rt/t/drops";
  o.qos.depth = 64;
  o.queue = 2;
  pneuma::dds::Reader reader(o);
  o.queue = 64;
  pneuma::dds::Writer writer(o);
  for (int i = 0; i < 3000 && writer.matched() == 0; ++i) sleep_ms(10);
  ASSERT_GT(writer.matched(), 0);
  for (int i = 0; i < 10; ++i) {
    pneuma::dds::Sample* s = writer.slot();
    ASSERT_NE(s, nullptr);
    s->stamp_ns = i;
    s->count = 1;
    s->v[0] = i + 1.0;
    writer.put();
  }
  const auto& k = reader.counters();
  for (int i = 0; i < 3000 && k.received + k.dropped < 10; ++i) sleep_ms(10);
  EXPECT_EQ(k.received, 2);
  EXPECT_EQ(k.dropped, 8);
  EXPECT_EQ(k.lost, 0);
  for (double want : {1.0, 2.0}) {
    const pneuma::dds::Sample* s = reader.front();
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->v[0], want);
    reader.pop();
  }
  EXPECT_EQ(reader.front(), nullptr);
}

TEST(DdsBlocks, StaleDataFaultsOneStepAfterTheStaleTime) {
  const Params a = {{"message", "float64_array"}, {"topic", "/t/stale"}, {"size", "1"}};
  BlockHarness pub("dds.publish", with(a, "15"));
  Params sp = with(a, "15");
  sp.insert({"stale", "5ms"});
  sp.insert({"startup", "100s"});
  BlockHarness sub("dds.subscribe", sp);
  pub.fix("u", 4.0);
  ASSERT_TRUE(exchange(pub, sub));
  EXPECT_EQ(sub.fault(), nullptr);
  // From here the publisher stalls. 5 ms at a 1 ms tick: ages 1…5 are fine, age 6 trips.
  sleep_ms(200);  // samples still on the way land now; they would make the steps fresh
  for (int i = 0; i < 1000 && sub.output("fresh") != 0; ++i) sub.tick();  // ends on the first step without one
  ASSERT_EQ(sub.output("age"), 1);
  for (int age = 2; age <= 5; ++age) {
    sub.tick();
    ASSERT_EQ(sub.output("age"), age);
    ASSERT_EQ(sub.fault(), nullptr) << "age " << age;
  }
  sub.tick();
  ASSERT_NE(sub.fault(), nullptr);
  EXPECT_NE(std::string(sub.fault()).find("stale data"), std::string::npos);
}

TEST(DdsBlocks, NoFirstSampleWithinStartupFaults) {
  BlockHarness sub(
      "dds.subscribe",
      with({{"message", "float64_array"}, {"topic", "/t/never"}, {"size", "1"}, {"stale", "5ms"}, {"startup", "20ms"}},
           "16"));
  sub.tick(20);
  EXPECT_EQ(sub.fault(), nullptr);
  sub.tick();
  EXPECT_NE(sub.fault(), nullptr);
}

TEST(DdsBlocks, LockstepChecksTheStampOfEachTick) {
  const Params a = {{"message", "joint_state"},
                    {"topic", "/t/lock"},
                    {"size", "1"},
                    {"mode", "lockstep"},
                    {"lockstep_timeout", "20s"}};
  BlockHarness pub("dds.publish", with(a, "17"), {.tick = "2ms"});
  BlockHarness sub("dds.subscribe", with(a, "17"));
  pub.fix("position", 1.0);
  // Tick 0 of both: stamps 0 = 0. Then the publisher's tick 1 is 2 ms, the subscriber's 1 ms.
  std::thread t([&] { pub.tick(2); });
  sub.tick();
  EXPECT_EQ(sub.fault(), nullptr);
  EXPECT_EQ(sub.output("stamp"), 0.0);
  sub.tick();
  t.join();
  ASSERT_NE(sub.fault(), nullptr);
  EXPECT_NE(std::string(sub.fault()).find("another tick"), std::string::npos);
}

TEST(DdsBlocks, LockstepWithoutAPeerTimesOutToAFault) {
  BlockHarness sub("dds.subscribe", with({{"message", "float64_array"},
                                          {"topic", "/t/alone"},
                                          {"size", "1"},
                                          {"mode", "lockstep"},
                                          {"lockstep_timeout", "200ms"}},
                                         "18"));
  sub.tick();
  ASSERT_NE(sub.fault(), nullptr);
  EXPECT_NE(std::string(sub.fault()).find("no sample"), std::string::npos);
}

TEST(DdsBlocks, ConfigurationErrorsNameTheParameter) {
  try {
    BlockHarness b("dds.publish", {{"message", "float64_array"}, {"topic", "/a//b"}, {"size", "1"}});
    FAIL() << "accepted a bad topic";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'topic': '/a//b' is not a ROS 2 topic name"), std::string::npos)
        << e.what();
  }
  try {
    BlockHarness b("dds.subscribe", {{"message", "float64_array"},
                                     {"topic", "/a"},
                                     {"size", "1"},
                                     {"mode", "lockstep"},
                                     {"reliability", "best_effort"}});
    FAIL() << "accepted lockstep over best effort";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("lockstep needs every sample"), std::string::npos) << e.what();
  }
  try {
    BlockHarness b("dds.subscribe", {{"message", "float64_array"}, {"topic", "/a"}, {"size", "1"}});
    FAIL() << "accepted a free-running subscriber without 'stale'";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("stale"), std::string::npos) << e.what();
  }
}

// The local addresses of this process's UDP sockets, from /proc/net/udp (hex IPv4 "0100007F"
// is 127.0.0.1) and the socket inodes behind /proc/self/fd.
std::vector<std::string> own_udp_addresses() {
  std::set<std::string> inodes;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) {
    std::error_code ec;
    const std::string target = std::filesystem::read_symlink(e.path(), ec).string();
    if (!ec && target.rfind("socket:[", 0) == 0) inodes.insert(target.substr(8, target.size() - 9));
  }
  std::vector<std::string> out;
  std::ifstream in("/proc/net/udp");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string slot, local, remote, st, queues, timer, retr, uid, timeout, inode;
    f >> slot >> local >> remote >> st >> queues >> timer >> retr >> uid >> timeout >> inode;
    if (inodes.count(inode) != 0) out.push_back(local.substr(0, local.find(':')));
  }
  return out;
}

TEST(DdsQos, KeepLastDepthIsThatOfRos2sDefaultProfile) {
  const pneuma::dds::QosOptions o;
  EXPECT_EQ(o.depth, 10);
  EXPECT_EQ(pneuma::dds::writer_qos(o).history().depth, 10);
  EXPECT_EQ(pneuma::dds::reader_qos(o).history().depth, 10);
}

// Ticks the publisher and the subscriber until a step of the subscriber has taken a sample,
// refused one for its values, or faulted (10 s at most). Not on `received`: the listener
// counts a sample as it puts it into the ring, so a step may see the count before the
// sample.
void exchange_until_handled(BlockHarness& pub, BlockHarness& sub) {
  for (int i = 0; i < 1000 && sub.fault() == nullptr && sub.output("fresh") == 0 && sub.output("nonfinite") == 0; ++i) {
    pub.tick();
    sub.tick();
    sleep_ms(10);
  }
}

TEST(DdsBlocks, AnInfinityFromThePeerFaultsNamingTheElementAndTheTopic) {
  const Params a = {{"message", "float64_array"}, {"topic", "/t/inf"}, {"size", "3"}};
  BlockHarness pub("dds.publish", with(a, "22"));
  Params sp = with(a, "22");
  sp.insert({"stale", "0"});
  BlockHarness sub("dds.subscribe", sp);  // on_nan: fault, the default
  pub.fix("u", {1.0, std::numeric_limits<double>::infinity(), 3.0});
  exchange_until_handled(pub, sub);
  ASSERT_NE(sub.fault(), nullptr) << "the sample with +inf reached the outputs: y[1] = " << sub.output("y", 1);
  EXPECT_NE(std::string(sub.fault()).find("+inf in y[1] of a sample on rt/t/inf"), std::string::npos) << sub.fault();
  EXPECT_GE(sub.output("nonfinite"), 1);                        // several samples may come in one step
  EXPECT_EQ(sub.outputs("y"), (std::vector<double>{0, 0, 0}));  // never the refused values
}

TEST(DdsBlocks, ANanInABoolArrayIsNotReadAsFalse) {
  BlockHarness pub("dds.publish", with({{"message", "float64_array"}, {"topic", "/t/nanbool"}, {"size", "2"}}, "23"));
  BlockHarness sub(
      "dds.subscribe",
      with({{"message", "float64_array"}, {"topic", "/t/nanbool"}, {"size", "2"}, {"element", "bool"}, {"stale", "0"}},
           "23"));
  pub.fix("u", {1.0, std::nan("")});
  exchange_until_handled(pub, sub);
  ASSERT_NE(sub.fault(), nullptr);
  EXPECT_NE(std::string(sub.fault()).find("NaN in y[1]"), std::string::npos) << sub.fault();
}

TEST(DdsBlocks, OnNanHoldKeepsTheLastFiniteSampleAndCountsTheOthers) {
  const Params a = {{"message", "joint_state"}, {"topic", "/t/hold"}, {"size", "2"}, {"effort", "true"}};
  BlockHarness pub("dds.publish", with(a, "24"));
  Params sp = with(a, "24");
  sp.insert({"stale", "0"});
  sp.insert({"on_nan", "hold"});
  BlockHarness sub("dds.subscribe", sp);
  pub.fix("position", {0.5, -0.5}).fix("effort", {1.0, 2.0});
  exchange_until_handled(pub, sub);
  ASSERT_EQ(sub.fault(), nullptr);
  ASSERT_EQ(sub.outputs("position"), (std::vector<double>{0.5, -0.5}));
  pub.fix("position", {0.25, 0.75}).fix("effort", {-std::numeric_limits<double>::infinity(), 2.0});
  for (int i = 0; i < 1000 && sub.output("nonfinite") == 0; ++i) {
    pub.tick();
    sub.tick();
    sleep_ms(10);
  }
  EXPECT_EQ(sub.fault(), nullptr);
  EXPECT_GE(sub.output("nonfinite"), 1);
  EXPECT_EQ(sub.outputs("position"), (std::vector<double>{0.5, -0.5}));  // the last finite sample
  EXPECT_EQ(sub.outputs("effort"), (std::vector<double>{1.0, 2.0}));
}

TEST(DdsBlocks, OnNanPassOutputsTheValueAndCountsIt) {
  const Params a = {{"message", "wrench_stamped"}, {"topic", "/t/pass"}};
  BlockHarness pub("dds.publish", with(a, "25"));
  Params sp = with(a, "25");
  sp.insert({"stale", "0"});
  sp.insert({"on_nan", "pass"});
  BlockHarness sub("dds.subscribe", sp);
  pub.fix("wrench", {1, 2, 3, std::nan(""), 5, 6});
  exchange_until_handled(pub, sub);
  EXPECT_EQ(sub.fault(), nullptr);  // the graph's own on_nan decides
  EXPECT_TRUE(std::isnan(sub.output("wrench", 3)));
  EXPECT_EQ(sub.output("wrench", 5), 6.0);
  EXPECT_GE(sub.output("nonfinite"), 1);
}

TEST(DdsBlocks, LockstepPublisherWaitsForATransientLocalReaderAndSaysWhatItFound) {
  // A free-running subscriber's reader is volatile: it would miss what the publisher wrote
  // before it discovered the writer, so it is not the reader lockstep waits for.
  const Params a = {{"message", "float64_array"}, {"topic", "/t/volatile"}, {"size", "1"}};
  Params sp = with(a, "26");
  sp.insert({"stale", "0"});
  BlockHarness sub("dds.subscribe", sp);
  sub.tick();
  Params pp = with(a, "26");
  pp.insert({"mode", "lockstep"});
  pp.insert({"lockstep_timeout", "1s"});
  BlockHarness pub("dds.publish", pp);
  pub.fix("u", 1.0);
  pub.tick();
  ASSERT_NE(pub.fault(), nullptr) << "a lockstep publisher wrote to a volatile reader only";
  const std::string why = pub.fault();
  EXPECT_NE(why.find("0 of 1 transient-local reader(s) matched on rt/t/volatile"), std::string::npos) << why;
  EXPECT_NE(why.find("1 other matched"), std::string::npos) << why;
  EXPECT_EQ(pub.output("sent"), 0);
}

TEST(DdsBlocks, LockstepPublisherWaitsForAsManyReadersAsItIsTold) {
  const Params a = {{"message", "float64_array"}, {"topic", "/t/two"}, {"size", "1"}, {"mode", "lockstep"}};
  Params sp = with(a, "27");
  sp.insert({"lockstep_timeout", "3s"});
  BlockHarness sub("dds.subscribe", sp);
  Params pp = with(a, "27");
  pp.insert({"readers", "2"});
  pp.insert({"lockstep_timeout", "1s"});
  BlockHarness pub("dds.publish", pp);
  pub.fix("u", 1.0);
  std::thread t([&] { sub.tick(); });  // activates the reader, then waits (in vain) for tick 0
  pub.tick();
  t.join();
  ASSERT_NE(pub.fault(), nullptr);
  EXPECT_NE(std::string(pub.fault()).find(" of 2 transient-local reader(s) matched on rt/t/two"), std::string::npos)
      << pub.fault();
  EXPECT_NE(sub.fault(), nullptr);  // and the reader saw nothing
}

TEST(DdsBlocks, LockstepLosesNoTickWhenThePublisherRunsFarAhead) {
  // The publisher's graph runs 300 ticks ahead before the subscriber's takes its second:
  // more than the subscriber's ring (64). Every tick arrives, in order, stamped with its
  // own time.
  const Params a = {{"message", "joint_state"}, {"topic", "/t/ahead"}, {"size", "1"}, {"mode", "lockstep"}};
  BlockHarness pub("dds.publish", with(a, "28"));
  BlockHarness sub("dds.subscribe", with(a, "28"));
  std::atomic<int> published{0};
  std::thread t([&] {
    for (int n = 0; n < 1000 && pub.fault() == nullptr; ++n) {
      pub.fix("position", static_cast<double>(n));
      pub.tick();
      published.fetch_add(1);
    }
  });
  sub.tick();  // activates the reader (the publisher waits for it) and takes tick 0
  for (int i = 0; i < 6000 && published.load() < 300; ++i) sleep_ms(10);
  ASSERT_GE(published.load(), 300);
  for (int n = 1; n < 1000 && sub.fault() == nullptr; ++n) {
    sub.tick();
    ASSERT_EQ(sub.output("position"), static_cast<double>(n)) << "tick " << n;
  }
  t.join();
  EXPECT_EQ(pub.fault(), nullptr) << pub.fault();
  EXPECT_EQ(sub.fault(), nullptr) << sub.fault();
  EXPECT_EQ(sub.output("received"), 1000);
  EXPECT_EQ(sub.output("dropped"), 0);
  EXPECT_DOUBLE_EQ(sub.output("stamp"), 0.999);
}

// What a UDP socket of a participant receives before the participant exists reaches it
// once it does, in order; after that, at once.
TEST(DdsLinks, WhatArrivesBeforeTheParticipantExistsIsHandedOnAfterwards) {
  struct Recorder final : eprosima::fastdds::rtps::TransportReceiverInterface {
    std::vector<std::string> got;
    void OnDataReceived(const eprosima::fastrtps::rtps::octet* data, const uint32_t size,
                        const pneuma::dds::ReceptionGate::Locator&,
                        const pneuma::dds::ReceptionGate::Locator&) override {
      got.emplace_back(reinterpret_cast<const char*>(data), size);
    }
  } r;
  pneuma::dds::ReceptionGate gate;
  const pneuma::dds::ReceptionGate::Locator local, remote;
  auto put = [&](const std::string& text) {
    gate.receive(&r, reinterpret_cast<const eprosima::fastrtps::rtps::octet*>(text.data()),
                 static_cast<std::uint32_t>(text.size()), local, remote);
  };
  put("SPDP answer");
  put("SEDP");
  EXPECT_TRUE(r.got.empty());
  gate.open();
  EXPECT_EQ(r.got, (std::vector<std::string>{"SPDP answer", "SEDP"}));
  put("DATA");
  EXPECT_EQ(r.got.back(), "DATA");
}

// A participant of another process (here: another participant, in Fast DDS itself) that
// announces an endpoint shows that it knows this participant: this participant then
// announces its own endpoints to it again, instead of leaving a first announcement that
// the other missed to Fast DDS's next discovery heartbeat, a second later.
TEST(DdsLinks, EndpointsAreAnnouncedAgainToAParticipantThatShowsItKnowsThisOne) {
  namespace fdds = eprosima::fastdds::dds;
  pneuma::dds::EndpointOptions o;
  o.participant.domain = 29;
  o.participant.transport = pneuma::dds::Transport::udp;
  o.topic = "rt/t/announced";
  pneuma::dds::Writer writer(o);

  struct Probe final : fdds::DomainParticipantListener {
    std::atomic<int> discovered{0}, announced_again{0};
    void on_publisher_discovery(fdds::DomainParticipant*,
                                eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
      if (info.info.topicName().to_string() != "rt/t/announced") return;
      if (info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) ++discovered;
      if (info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::CHANGED_QOS_WRITER) ++announced_again;
    }
  } probe;
  fdds::DomainParticipantQos q = fdds::PARTICIPANT_QOS_DEFAULT;
  q.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  // Fast DDS numbers the participants of a process on: after the earlier cases this one's
  // ports are well past the first five, where a peer looks by default.
  udp->maxInitialPeersRange = 200;
  q.transport().user_transports.push_back(udp);
  eprosima::fastrtps::rtps::Locator_t peer;
  peer.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, "127.0.0.1");
  q.wire_protocol().builtin.initialPeersList.push_back(peer);
  q.wire_protocol().builtin.metatrafficMulticastLocatorList.clear();
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* p = factory->create_participant(29, q, &probe, fdds::StatusMask::none());
  ASSERT_NE(p, nullptr);
  // An endpoint of the probe, for this participant to discover.
  const fdds::TypeSupport type = pneuma::dds::make_codec(pneuma::dds::Layout{})->type_support();
  type.register_type(p);
  fdds::Topic* topic = p->create_topic("rt/t/probe", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Subscriber* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  ASSERT_NE(sub->create_datareader(topic, fdds::DATAREADER_QOS_DEFAULT), nullptr);
  for (int i = 0; i < 3000 && probe.announced_again.load() == 0; ++i) sleep_ms(10);
  EXPECT_GE(probe.discovered.load(), 1);
  EXPECT_GE(probe.announced_again.load(), 1) << "the writer was announced once only";
  p->delete_contained_entities();
  factory->delete_participant(p);
}

TEST(DdsLinks, UdpStaysOnTheLoopbackInterface) {
  const auto before = own_udp_addresses();
  pneuma::dds::EndpointOptions o;
  o.participant.domain = 19;
  o.participant.transport = pneuma::dds::Transport::udp;
  o.topic = "rt/t/local";
  pneuma::dds::Reader reader(o);
  const auto after = own_udp_addresses();
  ASSERT_GT(after.size(), before.size());  // the participant opened its sockets
  for (const auto& a : after) EXPECT_EQ(a, "0100007F") << "a UDP socket bound to another address than 127.0.0.1";
}

TEST(DdsLinks, SharedMemoryOpensNoUdpSocket) {
  const auto before = own_udp_addresses();
  pneuma::dds::EndpointOptions o;
  o.participant.domain = 20;
  o.topic = "rt/t/shm";
  pneuma::dds::Reader reader(o);
  EXPECT_EQ(own_udp_addresses().size(), before.size());
}

}  // namespace
