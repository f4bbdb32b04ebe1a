// QosOptions → Fast DDS DataWriterQos / DataReaderQos: reliability, keep-last depth and
// volatile durability (ROS 2's default profile), deadline, synchronous publishing; lockstep:
// reliable, keep-all, transient-local (options.hpp).
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "dds/options.hpp"

namespace pneuma::dds {

/// Seconds as a DDS duration (whole seconds and nanoseconds).
eprosima::fastrtps::Duration_t duration(double s);
eprosima::fastdds::dds::DataWriterQos writer_qos(const QosOptions& o);
eprosima::fastdds::dds::DataReaderQos reader_qos(const QosOptions& o);

}  // namespace pneuma::dds
