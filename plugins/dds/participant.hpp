// One DomainParticipant per distinct ParticipantOptions in a process, shared by every
// dds block that names them and deleted with the last one. Transports: shared memory only,
// or UDPv4 restricted to one interface (127.0.0.1 by default) with unicast discovery
// to the given peers and no multicast locator: nothing leaves the machine unless a graph
// names another interface. Called from configure/activate/deactivate only (it locks).
//
// In the ROS 2 graph the participant is what an rmw implementation makes of a ROS 2
// context: USER_DATA "enclave=/;", and on topic ros_discovery_info (reliable,
// transient-local, keep-last 1) one rmw_dds_common/ParticipantEntitiesInfo that lists its
// nodes (EndpointOptions::node) with the GIDs of their readers and writers, published
// again whenever an endpoint comes or goes. So `ros2 node list` shows the graph's nodes
// and `ros2 node info` their topics.
//
// Discovery with other vendors: once a remote participant has announced an endpoint to
// this one (so it knows this participant), this participant announces its own endpoints
// to it again (see participant.cpp): an endpoint announcement that reached the remote
// before it knew this participant is otherwise repeated only by Fast DDS's 1 s heartbeat.
// Over UDP, what arrives while the participant is being created reaches it once it exists
// (reception_gate.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "dds/options.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Topic;
class TypeSupport;
class DataWriter;
class DataReader;
}  // namespace eprosima::fastdds::dds
namespace eprosima::fastrtps::rtps {
struct GUID_t;
}  // namespace eprosima::fastrtps::rtps

namespace pneuma::dds {

/// An RTPS GUID as the wire carries it: 12 bytes of prefix, 4 of entity id (also the
/// 16 bytes of a ROS 2 GID since Iron, and of a DDS instance handle in Fast DDS).
using Guid = std::array<std::uint8_t, 16>;

/// While alive, the calling thread runs SCHED_FIFO at `priority` (0: nothing changes),
/// so that the threads Fast DDS and the links create meanwhile inherit it; restores the
/// thread's policy after. Throws std::runtime_error when the system refuses.
class ScopedPriority {
 public:
  explicit ScopedPriority(int priority);
  ~ScopedPriority();
  ScopedPriority(const ScopedPriority&) = delete;
  ScopedPriority& operator=(const ScopedPriority&) = delete;

 private:
  bool changed_ = false;
  int policy_ = 0;
  int old_priority_ = 0;
};

/// What this participant knows of a reader's durability (remote readers from discovery,
/// its own from add_endpoint).
enum class Durability : std::uint8_t { unknown, volatile_, transient_local };

/// Remote readers of a topic that this participant has discovered.
struct DiscoveredReaders {
  int transient_local = 0, volatile_ = 0;
};

class Participant {
 public:
  /// The shared participant for `o`, created on first use; throws std::runtime_error
  /// when Fast DDS refuses it (the message says which option).
  static std::shared_ptr<Participant> get(const ParticipantOptions& o);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant& dds();
  /// The topic `name` of type `type` (registered once); throws when the name is taken
  /// with another type.
  eprosima::fastdds::dds::Topic& topic(const std::string& name, const eprosima::fastdds::dds::TypeSupport& type);

  /// This participant's own GUID (entity id 0x000001c1).
  Guid guid() const;
  /// An endpoint of `node`: listed on ros_discovery_info (published again now) and
  /// announced again to participants that discover this one late. Remove it before
  /// deleting it.
  void add_endpoint(const NodeName& node, eprosima::fastdds::dds::DataWriter* w);
  void add_endpoint(const NodeName& node, eprosima::fastdds::dds::DataReader* r, bool transient_local);
  void remove_endpoint(const void* entity);

  /// The durability a reader requested, as far as this participant knows it.
  Durability reader_durability(const Guid& reader) const;
  /// Remote readers on `topic` this participant has discovered (matched or not).
  DiscoveredReaders discovered_readers(const std::string& topic) const;

  struct Impl;

 private:
  explicit Participant(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// A Fast DDS GUID as a Guid.
Guid to_guid(const eprosima::fastrtps::rtps::GUID_t& g);

}  // namespace pneuma::dds
