// QosOptions → Fast DDS entity QoS (qos.hpp).
#include "dds/qos.hpp"

#include <algorithm>
#include <cmath>

namespace pneuma::dds {

namespace fdds = eprosima::fastdds::dds;

eprosima::fastrtps::Duration_t duration(double s) {
  const double whole = std::floor(s);
  return {static_cast<std::int32_t>(whole), static_cast<std::uint32_t>(std::llround((s - whole) * 1e9))};
}

namespace {

template <class Q>
void common_qos(Q& q, const QosOptions& o) {
  q.reliability().kind = o.reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  if (o.lockstep) {
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  } else {
    q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = o.depth;
    q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  }
  if (o.deadline_s > 0) q.deadline().period = duration(o.deadline_s);
}

}  // namespace

fdds::DataWriterQos writer_qos(const QosOptions& o) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  common_qos(q, o);
  if (o.lockstep) {
    // Keep-all, bounded: at most `depth` samples that some reader has not acknowledged.
    q.resource_limits().max_samples = o.depth;
    q.resource_limits().max_samples_per_instance = o.depth;
    q.resource_limits().allocated_samples = std::min(o.depth, 100);
  }
  q.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
  q.reliability().max_blocking_time = duration(0.1);
  // Unacknowledged samples are announced every 100 ms (Fast DDS: 3 s), so that a reader
  // that matched this writer after its first heartbeat asks for them soon.
  q.reliable_writer_qos().times.heartbeatPeriod = duration(0.1);
  return q;
}

fdds::DataReaderQos reader_qos(const QosOptions& o) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  common_qos(q, o);
  return q;
}

}  // namespace pneuma::dds
