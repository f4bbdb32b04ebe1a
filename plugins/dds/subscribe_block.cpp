// dds.subscribe — one ROS 2 topic into the graph (Fast DDS; idl/ros2_msgs.idl). Fast DDS's
// listener thread decodes each sample into a preallocated ring (reader.hpp); step() pops.
//   mode: free (real time): step() never waits: it takes every sample in the ring and
//     outputs the newest; age counts the block's periods since a sample came, in graph
//     time (a tick a real-time run skipped counts). Stale data: once age · period exceeds
//     `stale` (or no first sample within `startup` of the first step),
//     the block raises the graph's fault ("dds.subscribe: stale data"), which puts the
//     graph's actuators in their safe state and stops the run.
//   mode: lockstep (simulation only): step() of tick n waits (lockstep_timeout of wall
//     time) for the next sample, which it takes straight from the DDS reader (keep-all,
//     transient-local: none is lost, reader.hpp), and outputs exactly it; a stamped
//     message must carry the stamp n · tick (the publisher's graph runs the same tick),
//     else a fault. The publisher's graph sends one sample per tick, so the sample of
//     tick n is the n-th.
//   on_nan: a sample holding NaN or ±inf never reaches the graph unnoticed: fault (the
//     default: the block's fault names the value, the element and the topic), hold (the
//     sample is refused, the outputs keep the last finite one, age goes on growing), or
//     pass (it is output; the graph's own on_nan then decides). Each is counted
//     (nonfinite).
// The value outputs follow `message` and are 0 before the first sample; age is 0 on a step
// that got one, stamp 0 for float64_array (no header). The parameters are dds.publish's
// (block_params.cpp) and stale, startup, on_nan.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "block_params.hpp"
#include "dds/reader.hpp"
#include "pneuma/block.hpp"
#include "pneuma/plugin.hpp"

namespace pneuma::dds {

namespace {

class SubscribeBlock final : public Block {
 public:
  void configure(Config& c) override {
    p_ = read_common(c);
    const auto& l = p_.endpoint.layout;
    const std::uint32_t n = l.size;
    if (!p_.lockstep) {
      const double stale = c.real(
          "stale",
          {.unit = "s", .min = 0.0, .max = 3600.0, .doc = "fault when the newest sample is older (0: off); mode free"});
      const double startup = c.real(
          "startup",
          {.def = 2.0, .unit = "s", .min = 0.0, .max = 3600.0, .doc = "time allowed for the first sample; mode free"});
      stale_steps_ = stale > 0 ? static_cast<std::int64_t>(std::ceil(stale / c.period_s() - 1e-9)) : 0;
      startup_steps_ = static_cast<std::int64_t>(std::ceil(startup / c.period_s() - 1e-9));
      period_ticks_ = c.period_ticks();
    }
    const std::string on_nan =
        c.choice("on_nan", {.def = "fault",
                            .choices = {"fault", "hold", "pass"},
                            .doc = "a sample holding NaN or +-inf: fault (the graph stops in its safe state, the "
                                   "reason names value, element and topic), hold (refused: the outputs keep the "
                                   "last finite sample, age grows), pass (output as it is: the graph's on_nan "
                                   "decides); each is counted in nonfinite"});
    on_nan_ = on_nan == "hold" ? OnNan::hold : on_nan == "pass" ? OnNan::pass : OnNan::fault;
    const DependsOn after_only = p_.ordered ? DependsOn{"after"} : from_state;
    switch (l.message) {
      case Message::float64_array:
        if (p_.boolean)
          c.output("y", yb_, {.size = n, .doc = "values (> 0.5 is true)", .depends_on = after_only});
        else
          c.output("y", pos_, {.size = n, .doc = "Float64MultiArray.data", .depends_on = after_only});
        break;
      case Message::joint_state:
        c.output("position", pos_, {.size = n, .doc = "joint positions (rad or m)", .depends_on = after_only});
        if (l.velocity) c.output("velocity", vel_, {.size = n, .depends_on = after_only});
        if (l.effort) c.output("effort", eff_, {.size = n, .depends_on = after_only});
        break;
      case Message::wrench_stamped:
        c.output("wrench", pos_, {.size = 6, .unit = "N, N*m", .depends_on = after_only});
        break;
    }
    if (p_.ordered) c.input("after", after_, {.doc = "ordering only: this block steps after its source"});
    c.output("received", received_, {.doc = "samples decoded", .depends_on = after_only});
    c.output("dropped", dropped_, {.doc = "samples lost: ring full or lost on the wire", .depends_on = after_only});
    c.output("bad_size", bad_size_, {.doc = "samples refused: arrays of the wrong size", .depends_on = after_only});
    c.output("nonfinite", nonfinite_, {.doc = "samples that held NaN or +-inf (on_nan)", .depends_on = after_only});
    c.output("age", age_, {.doc = "steps since the newest sample", .depends_on = after_only});
    c.output("fresh", fresh_, {.doc = "a sample came this step", .depends_on = after_only});
    c.output("stamp", stamp_, {.unit = "s", .doc = "header stamp of the newest sample", .depends_on = after_only});
  }
  void activate() override {
    reader_ = std::make_unique<Reader>(p_.endpoint);
    first_n_ = last_n_ = -1;
    nnonfinite_ = 0;
    nonfinite_why_.clear();
    const std::uint32_t n = p_.endpoint.layout.values();
    for (std::uint32_t i = 0; i < n; ++i)
      for (const char* what : {"NaN", "+inf", "-inf"})
        nonfinite_why_.push_back(std::string("dds.subscribe: ") + what + " in " + element(i) + " of a sample on " +
                                 p_.endpoint.topic + " (on_nan: fault)");
  }
  void step(const Tick& tick) override {
    bool got = false;
    if (p_.lockstep) {
      Take t = Take::none;
      if (!wait_for([&] { return (t = reader_->take(lock_sample_)) != Take::none; }, p_.lockstep_timeout_s)) {
        fault("dds.subscribe: lockstep: no sample within lockstep_timeout");
        return;
      }
      if (t == Take::bad_size) {
        fault("dds.subscribe: lockstep: the sample of this tick has arrays of another size than the block's");
        return;
      }
      if (p_.endpoint.layout.stamped() && lock_sample_.stamp_ns != tick.n * p_.tick_ns) {
        fault("dds.subscribe: lockstep: the sample is stamped with another tick");
        return;
      }
      if (accept(lock_sample_)) {
        take(lock_sample_);
        got = true;
      }
    } else {
      while (const Sample* s = reader_->front()) {
        if (accept(*s)) {
          take(*s);
          got = true;
        }
        reader_->pop();
      }
    }
    nonfinite_ = nnonfinite_;
    if (first_n_ < 0) first_n_ = tick.n;
    if (got) last_n_ = tick.n;
    // In periods of graph time since the newest sample (or since the first step).
    const std::int64_t age = (tick.n - (last_n_ < 0 ? first_n_ : last_n_)) / period_ticks_;
    const auto& k = reader_->counters();
    received_ = k.received.load(std::memory_order_relaxed);
    dropped_ = k.dropped.load(std::memory_order_relaxed) + k.lost.load(std::memory_order_relaxed);
    bad_size_ = k.bad_size.load(std::memory_order_relaxed);
    age_ = age;
    fresh_ = got;
    if (stale_steps_ > 0 && (last_n_ < 0 ? age + 1 > startup_steps_ : age > stale_steps_))
      fault("dds.subscribe: stale data: no sample within 'stale' (or 'startup' for the first)");
  }
  void deactivate() override { reader_.reset(); }

 private:
  enum class OnNan : std::uint8_t { fault, hold, pass };

  // The port element of value i of a sample (the Layout's order).
  std::string element(std::uint32_t i) const {
    const auto& l = p_.endpoint.layout;
    const auto at = [](const char* port, std::uint32_t k) { return std::string(port) + "[" + std::to_string(k) + "]"; };
    switch (l.message) {
      case Message::float64_array:
        return at("y", i);
      case Message::wrench_stamped:
        return at("wrench", i);
      case Message::joint_state:
        break;
    }
    if (i < l.size) return at("position", i);
    i -= l.size;
    if (l.velocity && i < l.size) return at("velocity", i);
    if (l.velocity) i -= l.size;
    return at("effort", i);
  }
  // Whether the sample's values reach the outputs under on_nan (counts, may fault).
  bool accept(const Sample& s) noexcept {
    for (std::uint32_t i = 0; i < s.count; ++i) {
      const double x = s.v[i];
      if (std::isfinite(x)) continue;
      ++nnonfinite_;
      if (on_nan_ == OnNan::pass) return true;
      if (on_nan_ == OnNan::fault) fault(nonfinite_why_[3 * i + (std::isnan(x) ? 0 : x > 0 ? 1 : 2)].c_str());
      return false;
    }
    return true;
  }

  void take(const Sample& s) noexcept {
    const auto& l = p_.endpoint.layout;
    stamp_ = static_cast<double>(s.stamp_ns) * 1e-9;
    const double* v = s.v;
    if (p_.boolean) {
      for (std::uint32_t i = 0; i < l.size; ++i) yb_[i] = v[i] > 0.5;
      return;
    }
    for (std::uint32_t i = 0; i < pos_.size(); ++i) pos_[i] = *v++;
    if (l.velocity)
      for (std::uint32_t i = 0; i < l.size; ++i) vel_[i] = *v++;
    if (l.effort)
      for (std::uint32_t i = 0; i < l.size; ++i) eff_[i] = *v++;
  }

  CommonParams p_;
  OnNan on_nan_ = OnNan::fault;
  std::vector<std::string> nonfinite_why_;  ///< 3 per value: NaN, +inf, -inf
  std::int64_t nnonfinite_ = 0;
  Sample lock_sample_;
  std::unique_ptr<Reader> reader_;
  std::int64_t stale_steps_ = 0, startup_steps_ = 0, period_ticks_ = 1, first_n_ = -1, last_n_ = -1;
  Input<std::int64_t> after_;
  Output<double> pos_, vel_, eff_, stamp_;
  Output<bool> yb_, fresh_;
  Output<std::int64_t> received_, dropped_, bad_size_, nonfinite_, age_;
};

}  // namespace

void register_subscribe(Registry& r) {
  r.add<SubscribeBlock>("subscribe", "a ROS 2 topic into the graph over DDS, with drops and a stale-data fault");
}

}  // namespace pneuma::dds
