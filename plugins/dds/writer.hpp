// The publishing side: step() puts a Sample into a preallocated ring (try_put: never
// blocks, a full ring is a counted drop) and wakes the link's thread, which encodes it
// into the ROS 2 message and writes it with Fast DDS. Lockstep (EndpointOptions::qos.
// lockstep): the writer keeps every sample until each reader has acknowledged it (at
// most `depth` unacknowledged, then the thread waits, the ring fills and the block
// waits), so a transient-local reader that discovers the writer after the first samples
// still receives them all, in order. On stop() the thread writes what is left and, on a
// reliable topic, waits (up to 2 s) for the readers to acknowledge it, so the last tick
// of a lockstep run is not lost at the end.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "dds/options.hpp"
#include "dds/participant.hpp"
#include "dds/sample.hpp"
#include "dds/wake.hpp"
#include "pneuma/spsc_queue.hpp"

namespace pneuma::dds {

/// The readers a writer has matched, by the durability they requested.
struct MatchedReaders {
  int transient_local = 0, volatile_ = 0, unknown = 0;
};

class Writer {
 public:
  /// Creates the DataWriter (throws std::runtime_error naming what Fast DDS refused) and
  /// starts the thread.
  explicit Writer(const EndpointOptions& o);
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Real-time side: the slot to fill, or nullptr when the ring is full.
  Sample* slot() noexcept { return ring_.write_slot(); }
  /// Real-time side: hands the filled slot to the thread.
  void put() noexcept {
    ring_.publish();
    wake_.notify();
  }
  /// Readers matched now (any thread).
  int matched() const noexcept { return matched_.load(std::memory_order_acquire); }
  /// The matched readers by durability (any thread; it locks).
  MatchedReaders matched_readers() const;
  /// Readers of this writer's topic that this participant has discovered, matched or not.
  DiscoveredReaders discovered_readers() const;
  std::int64_t write_errors() const noexcept { return write_errors_.load(std::memory_order_relaxed); }
  void stop();

  struct Matches {
    std::atomic<int>& count;
    std::mutex mutex;
    std::vector<Guid> readers;
  };

 private:
  struct Dds;
  void run();
  EndpointOptions opts_;
  std::shared_ptr<Participant> participant_;
  std::unique_ptr<Dds> dds_;
  SpscQueue<Sample> ring_;
  Wake wake_;
  std::atomic<int> matched_{0};
  mutable Matches matches_{matched_, {}, {}};
  std::atomic<std::int64_t> write_errors_{0};
  std::atomic<bool> running_{false};
  std::atomic<std::int64_t> give_up_ns_{0};  ///< lockstep, once stopping: retry writes until then
  std::thread thread_;
};

}  // namespace pneuma::dds
