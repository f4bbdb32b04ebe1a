// A plugin built twice with different behaviour (VERSION_GAIN), to prove that loading a
// rebuilt library really runs the new code; and a block that reports a safety trip.
#include "pneuma/plugin.hpp"

#ifndef VERSION_GAIN
#error "VERSION_GAIN must be defined"
#endif

namespace {

/// y = VERSION_GAIN · u; counts its steps in the state "count" (handed over by name).
class Scale final : public pneuma::Block {
 public:
  void configure(pneuma::Config& c) override {
    c.input("u", u_);
    c.output("y", y_);
    c.output("count", count_out_);
    c.state("count", {&count_, 1});
  }
  void activate() override { count_ = 0; }
  void step(const pneuma::Tick&) override {
    y_ = VERSION_GAIN * *u_;
    count_ += 1;
    count_out_ = count_;
  }

 private:
  double count_ = 0;
  pneuma::Input<double> u_;
  pneuma::Output<double> y_, count_out_;
};

/// Reports a latched safety trip from tick `at` on.
class Tripper final : public pneuma::Block {
 public:
  void configure(pneuma::Config& c) override {
    at_ = c.integer("at", {.def = 0});
    c.output("tripped", out_);
    c.drives_actuators();
  }
  void step(const pneuma::Tick& tk) override {
    if (tk.n >= at_) tripped_ = true;
    out_ = tripped_;
  }
  void activate() override { tripped_ = false; }
  bool tripped() const noexcept override { return tripped_; }

 private:
  std::int64_t at_ = 0;
  bool tripped_ = false;
  pneuma::Output<bool> out_;
};

}  // namespace

#define STR2(x) #x
#define STR(x) STR2(x)
PNEUMA_PLUGIN("swapver", "v" STR(VERSION_GAIN)) {
  registry.add<Scale>("scale", "y = VERSION_GAIN·u");
  registry.add<Tripper>("tripper", "a latched trip from tick 'at'");
}
