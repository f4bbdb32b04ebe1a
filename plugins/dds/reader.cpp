#include "dds/reader.hpp"

#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "dds/codec.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"

namespace pneuma::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

class Listener final : public fdds::DataReaderListener {
 public:
  Listener(Codec& codec, SpscQueue<Sample>& ring, ReaderCounters& k) : codec_(codec), ring_(ring), k_(k) {}
  void on_data_available(fdds::DataReader* r) override {
    fdds::SampleInfo info;
    while (r->take_next_sample(codec_.message(), &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      Sample* s = ring_.write_slot();
      if (s == nullptr) {
        k_.dropped.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      if (!codec_.decode(*s)) {
        k_.bad_size.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      ring_.publish();
      k_.received.fetch_add(1, std::memory_order_relaxed);
    }
  }
  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) override {
    k_.lost.store(s.total_count, std::memory_order_relaxed);
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    k_.matched.store(s.current_count, std::memory_order_release);
  }

 private:
  Codec& codec_;
  SpscQueue<Sample>& ring_;
  ReaderCounters& k_;
};

}  // namespace

struct Reader::Dds {
  std::unique_ptr<Codec> codec;
  std::unique_ptr<Listener> listener;
  fdds::Subscriber* subscriber = nullptr;
  fdds::DataReader* reader = nullptr;
};

Reader::Reader(const EndpointOptions& o)
    : opts_(o), ring_(o.qos.lockstep ? 2 : o.queue), dds_(std::make_unique<Dds>()) {
  const ScopedPriority inherit(o.participant.priority);  // for the threads made here
  participant_ = Participant::get(o.participant);
  dds_->codec = make_codec(o.layout);
  auto& topic = participant_->topic(o.topic, dds_->codec->type_support());
  auto& p = participant_->dds();
  dds_->listener = std::make_unique<Listener>(*dds_->codec, ring_, counters_);
  dds_->subscriber = p.create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  // Lockstep: the block takes the samples itself (take()), the listener only counts.
  fdds::StatusMask mask = o.qos.lockstep ? fdds::StatusMask::none() : fdds::StatusMask::data_available();
  mask << fdds::StatusMask::sample_lost() << fdds::StatusMask::subscription_matched();
  if (dds_->subscriber != nullptr)
    dds_->reader = dds_->subscriber->create_datareader(&topic, reader_qos(o.qos), dds_->listener.get(), mask);
  if (dds_->reader == nullptr) {
    if (dds_->subscriber != nullptr) p.delete_subscriber(dds_->subscriber);
    throw std::runtime_error("Fast DDS refused a reader on '" + o.topic + "'");
  }
  participant_->add_endpoint(o.node, dds_->reader, o.qos.lockstep);
}

Take Reader::take(Sample& s) {
  fdds::SampleInfo info;
  while (dds_->reader->take_next_sample(dds_->codec->message(), &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (!dds_->codec->decode(s)) {
      counters_.bad_size.fetch_add(1, std::memory_order_relaxed);
      return Take::bad_size;
    }
    counters_.received.fetch_add(1, std::memory_order_relaxed);
    return Take::sample;
  }
  return Take::none;
}

Reader::~Reader() {
  participant_->remove_endpoint(dds_->reader);
  dds_->reader->set_listener(nullptr);
  dds_->subscriber->delete_datareader(dds_->reader);
  participant_->dds().delete_subscriber(dds_->subscriber);
}

}  // namespace pneuma::dds
