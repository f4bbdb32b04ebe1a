// valve_pwm.pwm — duty cycles to the 8 valve states (model/pwm.hpp); drives the actuators.
//   per period of N = period/tick ticks: valve k open for round(d_k N) ticks (inlets from the
//   start of the period, exhausts up to its end), pulses and gaps < min_pulse rounded away
// Input   duty   double[8] [0, 1]  [m1 in, m1 out, …, m4 out] (NaN counts as 0)
// Outputs valves bool[8]           true = open
//         switches int64[8]        valve state changes since the start (a pulse is two)
// Parameters: period s [20 ms, 50 ms] 40 ms (25 Hz; DESIGN §5: 20–50 Hz); min_pulse s
//   [0, period/2] 10 ms (the valves' response, paper §V); safe_state exhaust | hold
//   (exhaust: inlets closed, exhausts open; hold: all closed) applied by on_fault().
#include "pneuma/model/valves.hpp"
#include "valve_pwm/model/pwm.hpp"
#include "valve_pwm_blocks.hpp"

#include <cmath>

namespace pneuma::valve_pwm {

namespace {

using model::safe_valves;
using model::SwitchCounter;

class PwmBlock final : public Block {
 public:
  void configure(Config& c) override {
    const double period = c.real("period", {.def = 0.040, .unit = "s", .min = 0.020, .max = 0.050,
                                            .doc = "PWM period (20–50 Hz)"});
    const double min_pulse = c.real("min_pulse", {.def = 0.010, .unit = "s", .min = 0.0, .max = 0.025,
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
    c.input("duty", duty_, {.size = 8, .doc = "duty cycles in [0, 1], valve order as valves"});
    c.output("valves", valves_, {.size = 8, .doc = "[m1 in, m1 out, m2 in, m2 out, m3 in, m3 out, m4 in, m4 out]; true = open"});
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
      write_safe();
      return;
    }
    Pwm::Duties d{};
    for (int k = 0; k < 8; ++k) d[k] = duty_[k];
    write(pwm_.step(d));
  }
  void on_fault(const char*) noexcept override {
    faulted_ = true;
    write_safe();
  }

 private:
  void write(const Pwm::Valves& v) {
    counter_.count(v);
    for (int k = 0; k < 8; ++k) {
      valves_[k] = v[k];
      switches_[k] = counter_.switches()[k];
    }
  }
  void write_safe() { write(safe_valves(exhaust_safe_)); }
  Pwm pwm_;
  SwitchCounter counter_;
  bool exhaust_safe_ = true, faulted_ = false;
  Input<double> duty_;
  Output<bool> valves_;
  Output<std::int64_t> switches_;
};

}  // namespace

void register_pwm(Registry& r) { r.add<PwmBlock>("pwm", "software PWM of the 8 valves (20–50 Hz), safe state on fault"); }

}  // namespace pneuma::valve_pwm
