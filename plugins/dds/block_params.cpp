#include "block_params.hpp"

#include <chrono>
#include <cmath>
#include <thread>

namespace pneuma::dds {

CommonParams read_common(Config& c) {
  CommonParams p;
  auto& e = p.endpoint;
  auto& l = e.layout;
  const std::string msg = c.choice("message", {.choices = {"float64_array", "joint_state", "wrench_stamped"},
                                               .doc = "std_msgs/Float64MultiArray, sensor_msgs/JointState, "
                                                      "geometry_msgs/WrenchStamped"});
  l.message = msg == "joint_state"      ? Message::joint_state
              : msg == "wrench_stamped" ? Message::wrench_stamped
                                        : Message::float64_array;
  const std::string ros =
      c.text("topic", {.doc = "ROS 2 topic name, e.g. /wrist/joint_states (DDS: rt/wrist/joint_states)"});
  std::string why;
  e.topic = dds_topic_name(ros, &why);
  if (e.topic.empty()) c.error("parameter 'topic': '" + ros + "' is not a ROS 2 topic name: " + why);
  if (l.message != Message::wrench_stamped)
    l.size = static_cast<std::uint32_t>(
        c.integer("size", {.min = 1, .max = kMaxValues, .doc = "array length, or number of joints"}));
  if (l.message == Message::joint_state) {
    l.names = c.text("joints", {.def = "", .doc = "comma-separated joint names (empty: joint0, joint1, ...)"});
    l.velocity = c.flag("velocity", {.def = false, .doc = "carry velocity[] (a port of its own)"});
    l.effort = c.flag("effort", {.def = false, .doc = "carry effort[] (a port of its own)"});
    if (l.values() > kMaxValues)
      c.error("parameters must satisfy size * (1 + velocity + effort) <= " + std::to_string(kMaxValues) + "; got " +
              std::to_string(l.values()));
  }
  if (l.stamped()) l.frame_id = c.text("frame_id", {.def = "", .doc = "header.frame_id"});
  if (l.message == Message::float64_array) {
    l.label = c.text("label", {.def = "", .doc = "layout.dim[0].label"});
    p.boolean =
        c.choice("element",
                 {.def = "real", .choices = {"real", "bool"}, .doc = "port element type; bool travels as 0/1"}) ==
        "bool";
  }

  auto& pt = e.participant;
  pt.domain = static_cast<std::uint32_t>(c.integer("domain", {.def = 0, .min = 0, .max = 232, .doc = "DDS domain id"}));
  pt.transport = c.choice("transport", {.def = "shm",
                                        .choices = {"shm", "udp"},
                                        .doc = "shared memory (this machine), or UDPv4 on `interface`"}) == "udp"
                     ? Transport::udp
                     : Transport::shm;
  pt.interface = c.text("interface", {.def = "127.0.0.1", .doc = "UDP: the only interface used (whitelist)"});
  pt.priority =
      static_cast<int>(c.integer("priority", {.def = 0,
                                              .min = 0,
                                              .max = 98,
                                              .doc = "SCHED_FIFO priority of the DDS threads (0: SCHED_OTHER); "
                                                     "below the graph's real-time thread's"}));
  pt.peers = c.text("peers", {.def = "127.0.0.1", .doc = "UDP: comma-separated unicast discovery peers"});

  auto& q = e.qos;
  q.reliable = c.choice("reliability", {.def = "reliable", .choices = {"reliable", "best_effort"}}) == "reliable";
  q.depth = static_cast<std::int32_t>(c.integer(
      "depth", {.def = kRos2DefaultDepth,
                .min = 1,
                .max = 4096,
                .doc = "keep-last history depth (ROS 2's default profile: 10); mode lockstep: the most samples a "
                       "writer keeps unacknowledged (keep-all), beyond which the publisher waits"}));
  q.deadline_s = c.real("deadline", {.def = 0.0,
                                     .unit = "s",
                                     .min = 0.0,
                                     .max = 3600.0,
                                     .doc = "DDS deadline QoS (0: none); a reader with one matches only writers "
                                            "offering one at least as short"});
  e.queue = static_cast<std::uint32_t>(
      c.integer("queue", {.def = 64, .min = 2, .max = 65536, .doc = "ring slots between step() and the DDS thread"}));
  p.lockstep = c.choice("mode", {.def = "free",
                                 .choices = {"free", "lockstep"},
                                 .doc = "free: never waits (real time); lockstep (simulation only): every tick's "
                                        "sample reaches every reader, which waits for it (reliable, transient-local, "
                                        "keep-all)"}) == "lockstep";
  q.lockstep = p.lockstep;
  p.lockstep_timeout_s = c.real(
      "lockstep_timeout",
      {.def = 30.0, .unit = "s", .max = 3600.0, .above = 0.0, .doc = "lockstep: wall time to wait before a fault"});
  if (p.lockstep && !q.reliable)
    c.error("parameter 'reliability': lockstep needs every sample: use reliability: reliable (or mode: free)");
  p.ordered = c.flag("ordered", {.def = false,
                                 .doc = "declare an input 'after' (int64) that orders this block "
                                        "after its source in the tick"});
  const std::string node =
      c.text("node", {.def = "pneuma",
                      .doc = "the ROS 2 node this endpoint belongs to, as ROS 2 tools show it (ros_discovery_info): "
                             "name or /namespace/name"});
  e.node = ros_node_name(node, &why);
  if (e.node.name.empty()) c.error("parameter 'node': '" + node + "' is not a ROS 2 node name: " + why);
  p.tick_ns = std::llround(c.tick_s() * 1e9);
  return p;
}

bool wait_for_impl(bool (*ready)(void*), void* ctx, double timeout_s) {
  using clock = std::chrono::steady_clock;
  const auto end = clock::now() + std::chrono::duration<double>(timeout_s);
  for (int spin = 0; spin < 200; ++spin)
    if (ready(ctx)) return true;
  while (!ready(ctx)) {
    if (clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(20));
  }
  return true;
}

}  // namespace pneuma::dds
