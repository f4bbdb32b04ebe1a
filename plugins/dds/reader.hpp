// The subscribing side. Free-running (real time): Fast DDS's listener thread takes each
// sample, decodes it into a flat Sample and pushes it into a preallocated ring that
// step() pops (never blocking). Lockstep (simulation, EndpointOptions::qos.lockstep): no
// ring: the block takes the samples in order straight from the DDS reader (take()), which
// keeps all of them (keep-all: a reader that falls behind holds the writer back instead
// of losing samples). Counted: samples decoded, dropped because the ring was full,
// refused because their arrays did not have the layout's sizes, and lost on the wire
// (DDS SAMPLE_LOST).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include "dds/options.hpp"
#include "dds/sample.hpp"
#include "pneuma/spsc_queue.hpp"

namespace pneuma::dds {

class Participant;

struct ReaderCounters {
  std::atomic<std::int64_t> received{0}, dropped{0}, bad_size{0}, lost{0};
  std::atomic<int> matched{0};
};

enum class Take : std::uint8_t { none, sample, bad_size };

class Reader {
 public:
  /// Creates the DataReader (throws std::runtime_error naming what Fast DDS refused).
  explicit Reader(const EndpointOptions& o);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// Real-time side (free-running): the oldest sample not yet popped, or nullptr.
  const Sample* front() noexcept { return ring_.read_slot(); }
  void pop() noexcept { ring_.release(); }
  /// Lockstep: the next sample from DDS into `s` (sample), none yet (none), or the next
  /// one refused for its sizes (bad_size, counted). Not real-time: it may allocate.
  Take take(Sample& s);
  const ReaderCounters& counters() const noexcept { return counters_; }

 private:
  struct Dds;
  EndpointOptions opts_;
  std::shared_ptr<Participant> participant_;
  SpscQueue<Sample> ring_;
  ReaderCounters counters_;
  std::unique_ptr<Dds> dds_;
};

}  // namespace pneuma::dds
