#include "dds/writer.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>

#include "dds/codec.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"

namespace pneuma::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

class MatchCounter final : public fdds::DataWriterListener {
 public:
  explicit MatchCounter(std::atomic<int>& n) : n_(n) {}
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    n_.store(s.current_count, std::memory_order_release);
  }

 private:
  std::atomic<int>& n_;
};

}  // namespace

struct Writer::Dds {
  std::unique_ptr<Codec> codec;
  std::unique_ptr<MatchCounter> listener;
  fdds::Publisher* publisher = nullptr;
  fdds::DataWriter* writer = nullptr;
};

Writer::Writer(const EndpointOptions& o) : opts_(o), dds_(std::make_unique<Dds>()), ring_(o.queue) {
  const ScopedPriority inherit(o.participant.priority);  // for the threads made here
  participant_ = Participant::get(o.participant);
  dds_->codec = make_codec(o.layout);
  auto& topic = participant_->topic(o.topic, dds_->codec->type_support());
  auto& p = participant_->dds();
  dds_->publisher = p.create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  dds_->listener = std::make_unique<MatchCounter>(matched_);
  if (dds_->publisher != nullptr)
    dds_->writer = dds_->publisher->create_datawriter(&topic, writer_qos(o.qos), dds_->listener.get(),
                                                      fdds::StatusMask::publication_matched());
  if (dds_->writer == nullptr) {
    if (dds_->publisher != nullptr) p.delete_publisher(dds_->publisher);
    throw std::runtime_error("Fast DDS refused a writer on '" + o.topic + "'");
  }
  participant_->add_endpoint(o.node, dds_->writer);
  running_.store(true);
  thread_ = std::thread([this] { run(); });
}

void Writer::run() {
  for (;;) {
    const std::uint32_t word = wake_.prepare();
    bool wrote = false;
    while (const Sample* s = ring_.read_slot()) {
      dds_->codec->encode(*s);
      ring_.release();
      if (dds_->writer->write(dds_->codec->message()) != true) write_errors_.fetch_add(1, std::memory_order_relaxed);
      wrote = true;
    }
    if (!running_.load(std::memory_order_acquire)) break;
    if (!wrote) wake_.wait(word, 100'000'000);  // 100 ms: stop() is noticed without a wake
  }
}

void Writer::stop() {
  if (!thread_.joinable()) return;
  running_.store(false, std::memory_order_release);
  wake_.notify();
  thread_.join();
  if (opts_.qos.reliable) dds_->writer->wait_for_acknowledgments(duration(2.0));
}

Writer::~Writer() {
  stop();
  participant_->remove_endpoint(dds_->writer);
  dds_->publisher->delete_datawriter(dds_->writer);
  participant_->dds().delete_publisher(dds_->publisher);
}

}  // namespace pneuma::dds
