#include "dds/writer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>

#include "dds/codec.hpp"
#include "dds/qos.hpp"

namespace pneuma::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

class MatchListener final : public fdds::DataWriterListener {
 public:
  explicit MatchListener(Writer::Matches& m) : m_(m) {}
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    eprosima::fastrtps::rtps::GUID_t g;
    eprosima::fastrtps::rtps::iHandle2GUID(g, s.last_subscription_handle);
    const Guid reader = to_guid(g);
    {
      std::lock_guard<std::mutex> lock(m_.mutex);
      auto& v = m_.readers;
      if (s.current_count_change > 0 && std::find(v.begin(), v.end(), reader) == v.end()) v.push_back(reader);
      if (s.current_count_change < 0) v.erase(std::remove(v.begin(), v.end(), reader), v.end());
    }
    m_.count.store(s.current_count, std::memory_order_release);
  }

 private:
  Writer::Matches& m_;
};

}  // namespace

struct Writer::Dds {
  std::unique_ptr<Codec> codec;
  std::unique_ptr<MatchListener> listener;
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
  dds_->listener = std::make_unique<MatchListener>(matches_);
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

MatchedReaders Writer::matched_readers() const {
  std::vector<Guid> readers;
  {
    std::lock_guard<std::mutex> lock(matches_.mutex);
    readers = matches_.readers;
  }
  MatchedReaders out;
  for (const Guid& g : readers) {
    switch (participant_->reader_durability(g)) {
      case Durability::transient_local:
        ++out.transient_local;
        break;
      case Durability::volatile_:
        ++out.volatile_;
        break;
      case Durability::unknown:
        ++out.unknown;
        break;
    }
  }
  return out;
}

DiscoveredReaders Writer::discovered_readers() const { return participant_->discovered_readers(opts_.topic); }

void Writer::run() {
  for (;;) {
    const std::uint32_t word = wake_.prepare();
    bool wrote = false;
    while (const Sample* s = ring_.read_slot()) {
      dds_->codec->encode(*s);
      ring_.release();
      // A lockstep writer's history is full while its readers have not acknowledged
      // `depth` samples: write() then waits (max_blocking_time) and fails; try again,
      // until stop() has waited long enough.
      bool ok = dds_->writer->write(dds_->codec->message());
      while (!ok && opts_.qos.lockstep &&
             (running_.load(std::memory_order_acquire) || now_ns() < give_up_ns_.load(std::memory_order_acquire)))
        ok = dds_->writer->write(dds_->codec->message());
      if (!ok) write_errors_.fetch_add(1, std::memory_order_relaxed);
      wrote = true;
    }
    if (!running_.load(std::memory_order_acquire)) break;
    if (!wrote) wake_.wait(word, 100'000'000);  // 100 ms: stop() is noticed without a wake
  }
}

void Writer::stop() {
  if (!thread_.joinable()) return;
  give_up_ns_.store(now_ns() + 2'000'000'000, std::memory_order_release);
  running_.store(false, std::memory_order_release);
  wake_.notify();
  thread_.join();
  if (opts_.qos.reliable) dds_->writer->wait_for_acknowledgments(duration(2.0));
}

Writer::~Writer() {
  stop();
  participant_->remove_endpoint(dds_->writer);
  dds_->writer->set_listener(nullptr);
  dds_->publisher->delete_datawriter(dds_->writer);
  participant_->dds().delete_publisher(dds_->publisher);
}

}  // namespace pneuma::dds
