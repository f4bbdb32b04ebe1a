// What a dds block asks of DDS: the participant (domain, transport, interface), the topic
// with its ROS 2 message type, and the QoS. Read from the graph by the blocks
// (block_params.hpp), used by the links (writer.hpp, reader.hpp) on their own threads.
#pragma once

#include <cstdint>
#include <string>

namespace pneuma::dds {

/// The ROS 2 messages of idl/ros2_msgs.idl.
enum class Message : std::uint8_t { float64_array, joint_state, wrench_stamped };

/// "std_msgs::msg::dds_::Float64MultiArray_", the name ROS 2 registers on the wire.
const char* wire_type_name(Message m);

enum class Transport : std::uint8_t { shm, udp };

/// One participant per distinct ParticipantOptions in a process, shared by its blocks.
struct ParticipantOptions {
  std::uint32_t domain = 0;
  Transport transport = Transport::shm;
  /// UDP: the only interface used (whitelist) and the unicast discovery peer; no
  /// multicast locator is announced. 127.0.0.1 keeps everything on this machine.
  std::string interface = "127.0.0.1";
  std::string peers = "127.0.0.1";  ///< comma-separated unicast discovery peers (UDP)
  /// SCHED_FIFO priority of the DDS threads (Fast DDS's and the writer's), 0 = SCHED_OTHER.
  /// They inherit it from the thread that creates the participant and the endpoints
  /// (ScopedPriority, participant.hpp), for real-time runs on a loaded machine.
  int priority = 0;
  friend bool operator==(const ParticipantOptions&, const ParticipantOptions&) = default;
};

/// The keep-last depth of ROS 2's default QoS profile (rmw_qos_profile_default), the
/// default of every dds block and link.
inline constexpr std::int32_t kRos2DefaultDepth = 10;

struct QosOptions {
  bool reliable = true;
  std::int32_t depth = kRos2DefaultDepth;  ///< keep-last history depth; lockstep: see below
  double deadline_s = 0.0;                 ///< DDS deadline QoS (offered by a writer, requested by a reader); 0 = none
  /// Lockstep: every sample reaches every reader, including one that discovers the writer
  /// late: reliable, transient-local, keep-all; a writer holds at most `depth` samples
  /// its readers have not acknowledged (then write() waits), a reader takes them in order.
  bool lockstep = false;
};

/// The ROS 2 node an endpoint belongs to in the graph that ROS 2 tools see
/// (ros_discovery_info, participant.hpp): namespace "/" or "/a/b", name "pneuma".
struct NodeName {
  std::string ns = "/";
  std::string name = "pneuma";
  friend bool operator==(const NodeName&, const NodeName&) = default;
};

/// "/wrist/plant" → {"/wrist", "plant"}; "plant" → {"/", "plant"}; nullopt-like empty
/// name when `text` is not a ROS 2 node name (tokens of letters, digits and '_', not
/// starting with a digit). `why` gets the reason.
NodeName ros_node_name(const std::string& text, std::string* why);

/// The layout of one message in a flat sample of doubles.
struct Layout {
  Message message = Message::float64_array;
  std::uint32_t size = 1;                 ///< array length, or joint count (wrench: 6)
  bool velocity = false, effort = false;  ///< joint_state: fields carried besides position
  std::string names;                      ///< joint_state: comma-separated joint names (empty: joint0, joint1, …)
  std::string frame_id;                   ///< header.frame_id of stamped messages
  std::string label;                      ///< float64_array: layout.dim[0].label
  /// Doubles a sample of this layout carries.
  std::uint32_t values() const {
    if (message == Message::wrench_stamped) return 6;
    if (message == Message::joint_state) return size * (1u + (velocity ? 1u : 0u) + (effort ? 1u : 0u));
    return size;
  }
  bool stamped() const { return message != Message::float64_array; }
};

struct EndpointOptions {
  ParticipantOptions participant;
  std::string topic;  ///< DDS topic name, "rt/…"
  Layout layout;
  QosOptions qos;
  NodeName node;
  std::uint32_t queue = 64;  ///< slots of the ring between the block and the DDS thread
};

/// "rt/" + the ROS 2 name without its leading '/'; an empty string when `ros_name` is not
/// a ROS 2 topic name (letters, digits, '_' and '/'; no "//", no trailing '/', a token
/// does not start with a digit). `why` gets the reason.
std::string dds_topic_name(const std::string& ros_name, std::string* why);

}  // namespace pneuma::dds
