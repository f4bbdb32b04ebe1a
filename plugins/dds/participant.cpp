#include "dds/participant.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "dds/qos.hpp"
#include "dds/reception_gate.hpp"
#include "ros2_msgs.h"
#include "ros2_msgsPubSubTypes.h"

namespace pneuma::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::vector<std::pair<ParticipantOptions, std::weak_ptr<Participant>>>& registry() {
  static std::vector<std::pair<ParticipantOptions, std::weak_ptr<Participant>>> r;
  return r;
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(' '), e = item.find_last_not_of(' ');
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

rtps::Locator_t udp_locator(const std::string& address) {
  rtps::Locator_t loc;
  loc.kind = LOCATOR_KIND_UDPv4;
  if (!rtps::IPLocator::setIPv4(loc, address) || !rtps::IPLocator::isIPv4(address))
    throw std::runtime_error("'" + address + "' is not an IPv4 address");
  return loc;
}

// UDP: a transport that passes what arrives through a ReceptionGate (reception_gate.hpp).
struct GatedDescriptor final : public eprosima::fastdds::rtps::ChainingTransportDescriptor {
  GatedDescriptor(std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> low,
                  std::shared_ptr<ReceptionGate> g)
      : ChainingTransportDescriptor(std::move(low)), gate(std::move(g)) {}
  eprosima::fastdds::rtps::TransportInterface* create_transport() const override;
  std::shared_ptr<ReceptionGate> gate;
};

class GatedTransport final : public eprosima::fastdds::rtps::ChainingTransport {
 public:
  explicit GatedTransport(const GatedDescriptor& d) : ChainingTransport(d), descriptor_(d) {}
  eprosima::fastdds::rtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }
  bool send(rtps::SenderResource* low, const rtps::octet* data, std::uint32_t size, rtps::LocatorsIterator* begin,
            rtps::LocatorsIterator* end, const std::chrono::steady_clock::time_point& timeout) override {
    return low->send(data, size, begin, end, timeout);
  }
  void receive(eprosima::fastdds::rtps::TransportReceiverInterface* next, const rtps::octet* data, std::uint32_t size,
               const rtps::Locator_t& local, const rtps::Locator_t& remote) override {
    descriptor_.gate->receive(next, data, size, local, remote);
  }

 private:
  GatedDescriptor descriptor_;
};

eprosima::fastdds::rtps::TransportInterface* GatedDescriptor::create_transport() const {
  return new GatedTransport(*this);
}

fdds::DomainParticipantQos participant_qos(const ParticipantOptions& o, const std::shared_ptr<ReceptionGate>& gate) {
  fdds::DomainParticipantQos q = fdds::PARTICIPANT_QOS_DEFAULT;
  q.name("pneuma");
  // What rmw implementations put there: the ROS 2 security enclave ("/" without security).
  const std::string user_data = "enclave=/;";
  q.user_data().data_vec(std::vector<rtps::octet>(user_data.begin(), user_data.end()));
  q.transport().use_builtin_transports = false;
  auto& b = q.wire_protocol().builtin;
  if (o.transport == Transport::shm) {
    q.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    return q;
  }
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp_locator(o.interface);  // throws for a bad address
  udp->interfaceWhiteList.push_back(o.interface);
  q.transport().user_transports.push_back(std::make_shared<GatedDescriptor>(udp, gate));
  // Unicast discovery on the interface only: a metatraffic unicast locator on it (port 0:
  // Fast DDS puts the well-known port of the participant id), no multicast locator, and
  // the peers' well-known ports as initial peers.
  b.metatrafficMulticastLocatorList.clear();
  b.metatrafficUnicastLocatorList.clear();
  b.metatrafficUnicastLocatorList.push_back(udp_locator(o.interface));
  q.wire_protocol().default_unicast_locator_list.clear();
  q.wire_protocol().default_unicast_locator_list.push_back(udp_locator(o.interface));
  q.wire_protocol().default_multicast_locator_list.clear();
  b.initialPeersList.clear();
  for (const auto& peer : split_list(o.peers)) b.initialPeersList.push_back(udp_locator(peer));
  return q;
}

}  // namespace

ScopedPriority::ScopedPriority(int priority) {
  if (priority <= 0) return;
  sched_param old{};
  pthread_getschedparam(pthread_self(), &policy_, &old);
  old_priority_ = old.sched_priority;
  sched_param sp{};
  sp.sched_priority = priority;
  if (const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp); e != 0)
    throw std::runtime_error("SCHED_FIFO " + std::to_string(priority) + " for the DDS threads refused (" +
                             std::strerror(e) + "): run as root, grant CAP_SYS_NICE, or set priority: 0");
  changed_ = true;
}

ScopedPriority::~ScopedPriority() {
  if (!changed_) return;
  sched_param sp{};
  sp.sched_priority = old_priority_;
  pthread_setschedparam(pthread_self(), policy_, &sp);
}

Guid to_guid(const rtps::GUID_t& g) {
  Guid out{};
  std::memcpy(out.data(), g.guidPrefix.value, 12);
  std::memcpy(out.data() + 12, g.entityId.value, 4);
  return out;
}

namespace {

using Prefix = std::array<std::uint8_t, 12>;
Prefix prefix_of(const rtps::GUID_t& g) {
  Prefix p{};
  std::memcpy(p.data(), g.guidPrefix.value, 12);
  return p;
}

}  // namespace

struct Participant::Impl {
  struct Endpoint {
    const void* entity = nullptr;
    NodeName node;
    Guid guid{};
    fdds::DataWriter* writer = nullptr;
    fdds::DataReader* reader = nullptr;
  };
  struct KnownReader {
    std::string topic;
    Durability durability = Durability::unknown;
    bool remote = true;
  };

  fdds::DomainParticipant* p = nullptr;
  std::unique_ptr<fdds::DomainParticipantListener> listener;
  fdds::Publisher* info_publisher = nullptr;
  fdds::DataWriter* info_writer = nullptr;
  rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_ info;

  std::mutex endpoints_mutex;  // endpoints, info, and every call into an endpoint below
  std::vector<Endpoint> endpoints;

  mutable std::mutex known_mutex;  // readers, announced_to: taken in Fast DDS's callbacks
  std::map<Guid, KnownReader> readers;
  std::set<Prefix> announced_to;

  std::mutex announce_mutex;
  std::condition_variable announce_cv;
  bool announce_pending = false, stopping = false;
  std::thread announcer;

  void publish_info();  // endpoints_mutex held
  void announce_loop();
  // A remote participant has shown, by announcing an endpoint to this participant, that
  // it knows this participant: announce this participant's endpoints to it once more.
  void remote_endpoint_seen(const fdds::DomainParticipant* self, const rtps::GUID_t& endpoint) {
    if (prefix_of(endpoint) == prefix_of(self->guid())) return;  // its own endpoints are reported too
    {
      std::lock_guard<std::mutex> lock(known_mutex);
      if (!announced_to.insert(prefix_of(endpoint)).second) return;
    }
    std::lock_guard<std::mutex> lock(announce_mutex);
    announce_pending = true;
    announce_cv.notify_one();
  }
};

namespace {

class Listener final : public fdds::DomainParticipantListener {
 public:
  explicit Listener(Participant::Impl& impl) : impl_(impl) {}
  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT &&
        info.status != rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT)
      return;
    // Gone: should it come back, it discovers this participant anew.
    const Prefix gone = prefix_of(info.info.m_guid);
    std::lock_guard<std::mutex> lock(impl_.known_mutex);
    impl_.announced_to.erase(gone);
    for (auto it = impl_.readers.begin(); it != impl_.readers.end();)
      it = std::equal(gone.begin(), gone.end(), it->first.begin()) ? impl_.readers.erase(it) : std::next(it);
  }
  void on_subscriber_discovery(fdds::DomainParticipant* self, rtps::ReaderDiscoveryInfo&& info) override {
    const Guid g = to_guid(info.info.guid());
    if (prefix_of(info.info.guid()) == prefix_of(self->guid())) return;  // its own: add_endpoint() has them
    {
      std::lock_guard<std::mutex> lock(impl_.known_mutex);
      if (info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER) {
        impl_.readers.erase(g);
        return;
      }
      auto& r = impl_.readers[g];
      r.topic = info.info.topicName().to_string();
      r.durability = info.info.m_qos.m_durability.kind >= fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                         ? Durability::transient_local
                         : Durability::volatile_;
      r.remote = true;
    }
    impl_.remote_endpoint_seen(self, info.info.guid());
  }
  void on_publisher_discovery(fdds::DomainParticipant* self, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::REMOVED_WRITER) impl_.remote_endpoint_seen(self, info.info.guid());
  }

 private:
  Participant::Impl& impl_;
};

}  // namespace

void Participant::Impl::publish_info() {
  if (info_writer == nullptr) return;
  auto& nodes = info.node_entities_info_seq();
  nodes.clear();
  for (const auto& e : endpoints) {
    auto it = std::find_if(nodes.begin(), nodes.end(), [&](const auto& n) {
      return n.node_namespace() == e.node.ns && n.node_name() == e.node.name;
    });
    if (it == nodes.end()) {
      nodes.emplace_back();
      it = std::prev(nodes.end());
      it->node_namespace(e.node.ns);
      it->node_name(e.node.name);
    }
    rmw_dds_common::msg::dds_::Gid_ gid;
    std::copy(e.guid.begin(), e.guid.end(), gid.data().begin());
    (e.writer != nullptr ? it->writer_gid_seq() : it->reader_gid_seq()).push_back(gid);
  }
  info_writer->write(&info);
}

void Participant::Impl::announce_loop() {
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(announce_mutex);
      announce_cv.wait(lock, [this] { return announce_pending || stopping; });
      if (stopping) return;
      announce_pending = false;
    }
    // Setting an entity's QoS to what it is makes Fast DDS announce the endpoint anew,
    // to every participant it knows, as a new sample of its discovery topic.
    std::lock_guard<std::mutex> lock(endpoints_mutex);
    for (int round = 0; round < 2; ++round) {
      for (const auto& e : endpoints) {
        if (e.writer != nullptr) e.writer->set_qos(e.writer->get_qos());
        if (e.reader != nullptr) e.reader->set_qos(e.reader->get_qos());
      }
      if (info_writer != nullptr) info_writer->set_qos(info_writer->get_qos());
    }
  }
}

Participant::Participant(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

std::shared_ptr<Participant> Participant::get(const ParticipantOptions& o) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  auto& r = registry();
  for (auto it = r.begin(); it != r.end();) {
    auto sp = it->second.lock();
    if (!sp) {
      it = r.erase(it);
      continue;
    }
    if (it->first == o) return sp;
    ++it;
  }
  auto impl = std::make_unique<Impl>();
  impl->listener = std::make_unique<Listener>(*impl);
  const auto gate = std::make_shared<ReceptionGate>();
  impl->p = fdds::DomainParticipantFactory::get_instance()->create_participant(
      o.domain, participant_qos(o, gate), impl->listener.get(), fdds::StatusMask::none());
  gate->open();
  if (impl->p == nullptr)
    throw std::runtime_error("Fast DDS refused a participant on domain " + std::to_string(o.domain) +
                             (o.transport == Transport::udp ? " over UDP on " + o.interface : " over shared memory"));
  // ros_discovery_info as rmw makes it: reliable, transient-local, keep-last 1.
  fdds::TypeSupport info_type(new rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_PubSubType());
  info_type.register_type(impl->p);
  auto* topic = impl->p->create_topic("ros_discovery_info", info_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  impl->info_publisher = impl->p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  if (topic != nullptr && impl->info_publisher != nullptr) {
    fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = 1;
    q.reliable_writer_qos().times.heartbeatPeriod = duration(0.1);  // a late reader asks soon (Fast DDS: 3 s)
    impl->info_writer = impl->info_publisher->create_datawriter(topic, q);
  }
  if (impl->info_writer == nullptr) {
    impl->p->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(impl->p);
    throw std::runtime_error("Fast DDS refused the ros_discovery_info writer on domain " + std::to_string(o.domain));
  }
  std::copy_n(impl->p->guid().guidPrefix.value, 12, impl->info.gid().data().begin());
  std::copy_n(impl->p->guid().entityId.value, 4, impl->info.gid().data().begin() + 12);
  Impl* raw = impl.get();
  impl->announcer = std::thread([raw] { raw->announce_loop(); });
  std::shared_ptr<Participant> sp(new Participant(std::move(impl)));
  r.emplace_back(o, sp);
  return sp;
}

Participant::~Participant() {
  {
    std::lock_guard<std::mutex> lock(impl_->announce_mutex);
    impl_->stopping = true;
    impl_->announce_cv.notify_one();
  }
  impl_->announcer.join();
  std::lock_guard<std::mutex> lock(registry_mutex());
  impl_->p->set_listener(nullptr);
  impl_->p->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(impl_->p);
}

fdds::DomainParticipant& Participant::dds() { return *impl_->p; }

fdds::Topic& Participant::topic(const std::string& name, const fdds::TypeSupport& type) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  auto* p = impl_->p;
  if (p->find_type(type.get_type_name()).empty()) type.register_type(p);
  if (auto* d = p->lookup_topicdescription(name)) {
    if (d->get_type_name() != type.get_type_name())
      throw std::runtime_error("topic '" + name + "' already has type " + d->get_type_name() + " in this process");
    return *dynamic_cast<fdds::Topic*>(d);
  }
  auto* t = p->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error("Fast DDS refused topic '" + name + "'");
  return *t;
}

Guid Participant::guid() const { return to_guid(impl_->p->guid()); }

void Participant::add_endpoint(const NodeName& node, fdds::DataWriter* w) {
  std::lock_guard<std::mutex> lock(impl_->endpoints_mutex);
  impl_->endpoints.push_back({w, node, to_guid(w->guid()), w, nullptr});
  impl_->publish_info();
}

void Participant::add_endpoint(const NodeName& node, fdds::DataReader* r, bool transient_local) {
  const Guid g = to_guid(r->guid());
  {
    std::lock_guard<std::mutex> lock(impl_->known_mutex);
    impl_->readers[g] = {r->get_topicdescription()->get_name(),
                         transient_local ? Durability::transient_local : Durability::volatile_, false};
  }
  std::lock_guard<std::mutex> lock(impl_->endpoints_mutex);
  impl_->endpoints.push_back({r, node, g, nullptr, r});
  impl_->publish_info();
}

void Participant::remove_endpoint(const void* entity) {
  std::lock_guard<std::mutex> lock(impl_->endpoints_mutex);
  auto& v = impl_->endpoints;
  const auto it = std::find_if(v.begin(), v.end(), [&](const Impl::Endpoint& e) { return e.entity == entity; });
  if (it == v.end()) return;
  if (it->reader != nullptr) {
    std::lock_guard<std::mutex> known(impl_->known_mutex);
    impl_->readers.erase(it->guid);
  }
  v.erase(it);
  impl_->publish_info();
}

Durability Participant::reader_durability(const Guid& reader) const {
  std::lock_guard<std::mutex> lock(impl_->known_mutex);
  const auto it = impl_->readers.find(reader);
  return it == impl_->readers.end() ? Durability::unknown : it->second.durability;
}

DiscoveredReaders Participant::discovered_readers(const std::string& topic) const {
  DiscoveredReaders out;
  std::lock_guard<std::mutex> lock(impl_->known_mutex);
  for (const auto& [g, r] : impl_->readers) {
    if (!r.remote || r.topic != topic) continue;
    if (r.durability == Durability::transient_local)
      ++out.transient_local;
    else
      ++out.volatile_;
  }
  return out;
}

}  // namespace pneuma::dds
