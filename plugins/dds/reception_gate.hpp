// Fast DDS 2.9 sends a participant's first announcement (SPDP) while it enables the
// participant, before it registers the receivers of its sockets
// (RTPSParticipantImpl::enable), and drops what arrives in between. A peer that already
// runs answers that first announcement at once, and once (Cyclone DDS: again 1 s later):
// the answer was lost, and the peer discovered a second late. The participant's UDP
// transport (participant.cpp) passes what arrives through a ReceptionGate, which holds it
// until open() (the participant exists) and then hands it on, in the order it came.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/TransportReceiverInterface.h>

namespace pneuma::dds {

class ReceptionGate {
 public:
  using Receiver = eprosima::fastdds::rtps::TransportReceiverInterface;
  using Locator = eprosima::fastrtps::rtps::Locator_t;
  using Octet = eprosima::fastrtps::rtps::octet;

  /// A transport's receive thread: hands `data` to `next` now, or, before open(), later.
  void receive(Receiver* next, const Octet* data, std::uint32_t size, const Locator& local, const Locator& remote) {
    if (!open_.load(std::memory_order_acquire)) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!open_.load(std::memory_order_relaxed)) {
        held_.push_back({next, std::vector<Octet>(data, data + size), local, remote});
        return;
      }
    }
    next->OnDataReceived(data, size, local, remote);
  }
  /// The participant exists: hands on what was held, then lets everything through.
  void open() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Held& h : held_)
      h.next->OnDataReceived(h.data.data(), static_cast<std::uint32_t>(h.data.size()), h.local, h.remote);
    held_.clear();
    open_.store(true, std::memory_order_release);
  }

 private:
  struct Held {
    Receiver* next;
    std::vector<Octet> data;
    Locator local, remote;
  };
  std::atomic<bool> open_{false};
  std::mutex mutex_;
  std::vector<Held> held_;
};

}  // namespace pneuma::dds
