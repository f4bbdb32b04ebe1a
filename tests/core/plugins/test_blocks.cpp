// Blocks that misbehave on purpose, for the framework's own tests.
#include <ctime>
#include <stdexcept>
#include <string>

#include "pneuma/plugin.hpp"

#ifndef TEST_LIB_NAME
#define TEST_LIB_NAME "test"
#endif

namespace {

int g_live = 0;

/// Counts live instances, so a test can prove that a failed load leaves none.
class Counted : public pneuma::Block {
 public:
  Counted() { ++g_live; }
  ~Counted() override { --g_live; }
  void configure(pneuma::Config& c) override {
    c.input("u", u_);
    c.output("y", y_);
  }
  void step(const pneuma::Tick&) override { y_ = *u_; }

 private:
  pneuma::Input<double> u_;
  pneuma::Output<double> y_;
};

/// configure() fails with a message.
class Fails final : public Counted {
 public:
  void configure(pneuma::Config& c) override {
    Counted::configure(c);
    c.error("deliberately refuses to configure: no valve calibration");
  }
};

/// configure() throws.
class ThrowsInConfigure final : public Counted {
 public:
  void configure(pneuma::Config&) override { throw std::runtime_error("calibration file not found"); }
};

/// step() throws at tick `at`, or raises a fault at tick `fault_at`.
class Misbehaves final : public pneuma::Block {
 public:
  void configure(pneuma::Config& c) override {
    throw_at_ = c.integer("throw_at", {.def = -1});
    fault_at_ = c.integer("fault_at", {.def = -1});
    message_ = c.text("message", {.def = "sensor driver crashed", .doc = "what the exception says"});
    c.output("y", y_);
  }
  void step(const pneuma::Tick& tk) override {
    if (tk.n == throw_at_) throw std::runtime_error(message_);
    if (tk.n == fault_at_) fault("NaN on input");
    y_ = static_cast<double>(tk.n);
  }

 private:
  std::int64_t throw_at_ = -1, fault_at_ = -1;
  std::string message_;
  pneuma::Output<double> y_;
};

/// An actuator: open follows the command until the graph's safe state closes it.
class Valve final : public pneuma::Block {
 public:
  void configure(pneuma::Config& c) override {
    c.input("command", cmd_);
    c.output("open", open_);
    c.drives_actuators();
  }
  void step(const pneuma::Tick&) override { open_ = *cmd_; }
  void on_fault(const char*) noexcept override { open_ = false; }

 private:
  pneuma::Input<bool> cmd_;
  pneuma::Output<bool> open_;
};

/// Busy-waits `busy_us` at tick `at` (an overrun on purpose; not real-time safe).
class Slow final : public pneuma::Block {
 public:
  void configure(pneuma::Config& c) override {
    at_ = c.integer("at", {.def = 100});
    busy_ns_ = c.integer("busy_us", {.def = 3000}) * 1000;
    c.output("y", y_);
  }
  void step(const pneuma::Tick& tk) override {
    if (tk.n == at_) {
      timespec t0{}, t{};
      clock_gettime(CLOCK_MONOTONIC, &t0);
      do clock_gettime(CLOCK_MONOTONIC, &t);
      while ((t.tv_sec - t0.tv_sec) * 1000000000LL + (t.tv_nsec - t0.tv_nsec) < busy_ns_);
    }
    y_ = static_cast<double>(tk.n);
  }

 private:
  std::int64_t at_ = 100, busy_ns_ = 0;
  pneuma::Output<double> y_;
};

}  // namespace

extern "C" BOOST_SYMBOL_EXPORT int pneuma_test_live_count() { return g_live; }

PNEUMA_PLUGIN(TEST_LIB_NAME, "0.1.0") {
  registry.add<Counted>("counted", "y = u, counting live instances");
  registry.add<Fails>("fails", "fails in configure");
  registry.add<ThrowsInConfigure>("throws_in_configure", "throws in configure");
  registry.add<Misbehaves>("misbehaves", "throws or faults at a given tick");
  registry.add<Valve>("valve", "an actuator with a safe state");
  registry.add<Slow>("slow", "busy-waits at one tick");
}
