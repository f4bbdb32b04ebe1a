// dds.publish — one ROS 2 topic out of the graph (Fast DDS; the message types of
// idl/ros2_msgs.idl). step() copies its inputs into a preallocated ring slot, stamps it
// with the graph's time (header.stamp = n · tick, integer nanoseconds) and wakes the
// writer thread (writer.hpp): no allocation, no lock, no blocking call; a full ring is
// a counted drop. mode: lockstep (simulation only): every tick's sample reaches every
// reader. Before the first sample the block waits for `readers` matched readers that
// requested transient-local durability (a volatile one would lose what was written before
// it discovered the writer, which another vendor's reader may do well after this side
// has matched it); the writer keeps what they have not acknowledged (writer.hpp), and
// when the ring is full the block waits for a free slot (each wait: lockstep_timeout of
// wall time, then a fault saying what was missing).
// The inputs follow `message`; the parameters, the same for dds.subscribe, are read in
// block_params.cpp.
#include <algorithm>
#include <memory>
#include <string>

#include "block_params.hpp"
#include "dds/writer.hpp"
#include "pneuma/block.hpp"
#include "pneuma/plugin.hpp"

namespace pneuma::dds {

namespace {

class PublishBlock final : public Block {
 public:
  void configure(Config& c) override {
    p_ = read_common(c);
    const auto& l = p_.endpoint.layout;
    const std::uint32_t n = l.size;
    switch (l.message) {
      case Message::float64_array:
        if (p_.boolean)
          c.input("u", ub_, {.size = n, .doc = "values (sent as 0/1)"});
        else
          c.input("u", u_, {.size = n, .doc = "values (Float64MultiArray.data)"});
        break;
      case Message::joint_state:
        c.input("position", pos_, {.size = n, .doc = "joint positions (rad or m)"});
        if (l.velocity) c.input("velocity", vel_, {.size = n, .doc = "joint velocities (rad/s or m/s)"});
        if (l.effort) c.input("effort", eff_, {.size = n, .doc = "joint efforts (N*m or N)"});
        break;
      case Message::wrench_stamped:
        c.input("wrench", pos_, {.size = 6, .unit = "N, N*m", .doc = "force x y z, torque x y z"});
        break;
    }
    if (p_.ordered) c.input("after", after_, {.doc = "ordering only: this block steps after its source"});
    readers_ = static_cast<int>(
        c.integer("readers", {.def = 1,
                              .min = 1,
                              .max = 1000,
                              .doc = "mode lockstep: transient-local readers to wait for before the first sample"}));
    c.output("sent", sent_, {.doc = "samples handed to the DDS thread"});
    c.output("dropped", dropped_, {.doc = "samples dropped: the ring was full"});
  }
  void activate() override {
    writer_ = std::make_unique<Writer>(p_.endpoint);
    nsent_ = ndropped_ = 0;
    matched_once_ = !p_.lockstep;
  }
  void step(const Tick& tick) override {
    if (!matched_once_) {
      DiscoveredReaders seen;  // the most of each kind at any time of the wait, for the fault
      if (!wait_for(
              [&] {
                const DiscoveredReaders d = writer_->discovered_readers();
                seen.transient_local = std::max(seen.transient_local, d.transient_local);
                seen.volatile_ = std::max(seen.volatile_, d.volatile_);
                return writer_->matched_readers().transient_local >= readers_;
              },
              p_.lockstep_timeout_s)) {
        no_readers_fault(seen);
        return;
      }
      matched_once_ = true;
    }
    Sample* s = writer_->slot();
    if (s == nullptr && p_.lockstep && wait_for([this] { return writer_->slot() != nullptr; }, p_.lockstep_timeout_s))
      s = writer_->slot();
    if (s == nullptr) {
      ++ndropped_;
      if (p_.lockstep)
        fault(
            "dds.publish: lockstep: the ring stayed full for lockstep_timeout: the readers did not acknowledge "
            "the samples before");
    } else {
      fill(*s, tick);
      writer_->put();
      ++nsent_;
    }
    sent_ = nsent_;
    dropped_ = ndropped_;
  }
  void deactivate() override { writer_.reset(); }

 private:
  // Lockstep only (simulation: the message is composed here, once).
  void no_readers_fault(const DiscoveredReaders& d) {
    const MatchedReaders m = writer_->matched_readers();
    why_ = "dds.publish: lockstep: " + std::to_string(m.transient_local) + " of " + std::to_string(readers_) +
           " transient-local reader(s) matched on " + p_.endpoint.topic + " within lockstep_timeout (" +
           std::to_string(m.volatile_ + m.unknown) + " other matched";
    if (d.volatile_ > 0)
      why_ += "; " + std::to_string(d.volatile_) +
              " volatile reader(s) of another participant seen: lockstep needs readers with durability "
              "transient_local, a volatile one misses the ticks written before it discovers this writer";
    why_ += ")";
    fault(why_.c_str());
  }

  void fill(Sample& s, const Tick& tick) const noexcept {
    const auto& l = p_.endpoint.layout;
    s.stamp_ns = tick.n * p_.tick_ns;
    s.count = l.values();
    double* v = s.v;
    if (p_.boolean) {
      for (std::uint32_t i = 0; i < l.size; ++i) *v++ = ub_[i] ? 1.0 : 0.0;
      return;
    }
    const Input<double>& first = l.message == Message::float64_array ? u_ : pos_;
    for (std::uint32_t i = 0; i < first.size(); ++i) *v++ = first[i];
    if (l.velocity)
      for (std::uint32_t i = 0; i < l.size; ++i) *v++ = vel_[i];
    if (l.effort)
      for (std::uint32_t i = 0; i < l.size; ++i) *v++ = eff_[i];
  }

  CommonParams p_;
  std::unique_ptr<Writer> writer_;
  bool matched_once_ = true;
  int readers_ = 1;
  std::string why_;
  std::int64_t nsent_ = 0, ndropped_ = 0;
  Input<double> u_, pos_, vel_, eff_;
  Input<bool> ub_;
  Input<std::int64_t> after_;
  Output<std::int64_t> sent_, dropped_;
};

}  // namespace

void register_publish(Registry& r) {
  r.add<PublishBlock>("publish",
                      "a ROS 2 topic out of the graph over DDS (Float64MultiArray, JointState, WrenchStamped)");
}

}  // namespace pneuma::dds
