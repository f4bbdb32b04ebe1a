// Signal sources: step, ramp, sine, square, chirp. Time is the tick's t = n·tick; a
// switching instant is turned into a tick index at configure so that it is exact.
#include <cmath>
#include <numbers>

#include "basic.hpp"

namespace pneuma::basic {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// First tick at or after time t (s).
std::int64_t tick_at(double t, double tick_s) { return static_cast<std::int64_t>(std::ceil(t / tick_s - 1e-9)); }

/// y = initial for t < time, final from then on.
class Step final : public Block {
 public:
  void configure(Config& c) override {
    const double t = c.real("time", {.def = 0.0, .unit = "s", .min = 0.0, .doc = "switching time"});
    y0_ = c.real("initial", {.def = 0.0, .doc = "value before the step"});
    y1_ = c.real("final", {.def = 1.0, .doc = "value from the step on"});
    at_ = tick_at(t, c.tick_s());
    c.output("y", y_);
  }
  void step(const Tick& tk) override { y_ = tk.n >= at_ ? y1_ : y0_; }

 private:
  double y0_ = 0, y1_ = 1;
  std::int64_t at_ = 0;
  Output<double> y_;
};

/// y = initial + slope·max(0, t − start)
class Ramp final : public Block {
 public:
  void configure(Config& c) override {
    start_ = c.real("start", {.def = 0.0, .unit = "s", .min = 0.0, .doc = "time the ramp starts"});
    slope_ = c.real("slope", {.def = 1.0, .doc = "rate of change per second"});
    y0_ = c.real("initial", {.def = 0.0, .doc = "value before the start"});
    c.output("y", y_);
  }
  void step(const Tick& tk) override { y_ = y0_ + slope_ * std::max(0.0, tk.t - start_); }

 private:
  double start_ = 0, slope_ = 1, y0_ = 0;
  Output<double> y_;
};

/// y = bias + amplitude·sin(2π f t + phase)
class Sine final : public Block {
 public:
  void configure(Config& c) override {
    a_ = c.real("amplitude", {.def = 1.0});
    f_ = c.real("frequency", {.def = 1.0, .unit = "Hz", .min = 0.0});
    ph_ = c.real("phase", {.def = 0.0, .unit = "rad"});
    b_ = c.real("bias", {.def = 0.0});
    c.output("y", y_);
  }
  void step(const Tick& tk) override { y_ = b_ + a_ * std::sin(kTwoPi * f_ * tk.t + ph_); }

 private:
  double a_ = 1, f_ = 1, ph_ = 0, b_ = 0;
  Output<double> y_;
};

/// y = bias + amplitude·square(2π f t + phase, duty): +amplitude for the first `duty`
/// of each period, −amplitude for the rest (MATLAB's square()).
class Square final : public Block {
 public:
  void configure(Config& c) override {
    a_ = c.real("amplitude", {.def = 1.0});
    f_ = c.real("frequency", {.def = 1.0, .unit = "Hz", .min = 0.0});
    duty_ = c.real("duty", {.def = 0.5, .min = 0.0, .max = 1.0, .doc = "fraction of the period at +amplitude"});
    ph_ = c.real("phase", {.def = 0.0, .unit = "rad"});
    b_ = c.real("bias", {.def = 0.0});
    c.output("y", y_);
  }
  void step(const Tick& tk) override {
    double cyc = (f_ * tk.t + ph_ / kTwoPi);
    cyc -= std::floor(cyc);
    y_ = b_ + (cyc < duty_ ? a_ : -a_);
  }

 private:
  double a_ = 1, f_ = 1, duty_ = 0.5, ph_ = 0, b_ = 0;
  Output<double> y_;
};

/// Linear chirp from f0 to f1 over `duration`, then f1: y = A·sin(2π(f0 t + (f1−f0) t²/(2T))).
class Chirp final : public Block {
 public:
  void configure(Config& c) override {
    a_ = c.real("amplitude", {.def = 1.0});
    f0_ = c.real("f0", {.def = 0.1, .unit = "Hz", .min = 0.0, .doc = "start frequency"});
    f1_ = c.real("f1", {.def = 10.0, .unit = "Hz", .min = 0.0, .doc = "end frequency"});
    T_ = c.real("duration", {.def = 10.0, .unit = "s", .above = 0.0, .doc = "sweep time"});
    c.output("y", y_);
  }
  void step(const Tick& tk) override {
    const double t = tk.t;
    double phase;
    if (t <= T_) {
      phase = kTwoPi * (f0_ * t + 0.5 * (f1_ - f0_) * t * t / T_);
    } else {
      phase = kTwoPi * (f0_ * T_ + 0.5 * (f1_ - f0_) * T_ + f1_ * (t - T_));
    }
    y_ = a_ * std::sin(phase);
  }

 private:
  double a_ = 1, f0_ = 0.1, f1_ = 10, T_ = 10;
  Output<double> y_;
};

}  // namespace

void register_sources(Registry& r) {
  r.add<Step>("step", "y = initial before time, final after");
  r.add<Ramp>("ramp", "y = initial + slope·max(0, t − start)");
  r.add<Sine>("sine", "y = bias + amplitude·sin(2π·frequency·t + phase)");
  r.add<Square>("square", "y = bias ± amplitude, duty fraction high (MATLAB square)");
  r.add<Chirp>("chirp", "linear frequency sweep f0 → f1 over duration");
}

}  // namespace pneuma::basic
