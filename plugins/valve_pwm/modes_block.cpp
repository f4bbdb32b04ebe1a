// valve_pwm.modes — three-mode PWM of the 4 muscles (model/pwm.hpp ModePwm): fill (inlet
// open), hold (both shut), vent (exhaust open). Drives the actuators.
//   per period of N = period/tick ticks, command u of muscle i latched at its start:
//   u > 0: inlet open for pulse_ticks(u) ticks; u < 0: exhaust open for pulse_ticks(−u);
//   the rest of the period: hold. Pulses and gaps < min_pulse are rounded away.
// Input   command double[4] [−1, 1] per muscle m1 … m4 (NaN counts as 0: hold)
// Outputs valves bool[8] [m1 in, m1 out, …, m4 out]; switches int64[8] (state changes)
// Parameters: period s [2 ms, 100 ms] 20 ms (whole ticks); min_pulse s [0, period/2] 3 ms;
//   safe_state exhaust | hold (applied by on_fault()).
#include <cmath>

#include "pneuma/model/valves.hpp"
#include "valve_pwm/model/pwm.hpp"
#include "valve_pwm_blocks.hpp"

namespace pneuma::valve_pwm {

namespace {

class ModesBlock final : public Block {
 public:
  void configure(Config& c) override {
    const double period = c.real("period", {.def = 0.020, .unit = "s", .min = 0.002, .max = 0.1,
                                            .doc = "PWM period (whole ticks)"});
    const double min_pulse = c.real("min_pulse", {.def = 0.003, .unit = "s", .min = 0.0, .max = 0.05,
                                                  .doc = "shortest pulse or gap a valve is given"});
    exhaust_safe_ = c.choice("safe_state", {.def = "exhaust", .choices = {"exhaust", "hold"},
                                            .doc = "on a fault: exhaust (inlets closed, exhausts open) or hold (all closed)"}) ==
                    "exhaust";
    const double tick = c.period_s();
    const int n = static_cast<int>(std::lround(period / tick));
    if (!c.describing() && std::abs(n * tick - period) > 1e-9 * period)
      c.error("parameter 'period' must be a whole multiple of the block's period");
    c.require("2*min_pulse <= period", "a pulse and a gap fit in one period");
    pwm_.configure(n, static_cast<int>(std::lround(min_pulse / tick)));
    c.input("command", command_, {.size = 4, .doc = "per muscle: > 0 fill duty, < 0 vent duty, 0 hold"});
    c.output("valves", valves_, {.size = 8, .doc = "[m1 in, m1 out, …, m4 out]; true = open"});
    c.output("switches", switches_, {.size = 8, .doc = "valve state changes since the start"});
    c.drives_actuators();
  }
  void activate() override {
    pwm_.reset();
    counter_.reset();
    faulted_ = false;
  }
  void step(const Tick&) override {
    if (faulted_) {
      write(model::safe_valves(exhaust_safe_));
      return;
    }
    write(pwm_.step({command_[0], command_[1], command_[2], command_[3]}));
  }
  void on_fault(const char*) noexcept override {
    faulted_ = true;
    write(model::safe_valves(exhaust_safe_));
  }

 private:
  void write(const model::Valves& v) {
    counter_.count(v);
    for (int k = 0; k < 8; ++k) {
      valves_[k] = v[k];
      switches_[k] = counter_.switches()[k];
    }
  }
  ModePwm pwm_;
  model::SwitchCounter counter_;
  bool exhaust_safe_ = true, faulted_ = false;
  Input<double> command_;
  Output<bool> valves_;
  Output<std::int64_t> switches_;
};

}  // namespace

void register_modes(Registry& r) {
  r.add<ModesBlock>("modes", "three-mode PWM of the 4 muscles: fill, hold, vent; switch counter");
}

}  // namespace pneuma::valve_pwm
