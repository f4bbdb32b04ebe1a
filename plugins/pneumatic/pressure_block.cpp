// pneumatic.pressure — four muscle pressure regulators on on/off valves: fill (inlet open),
// hold (both shut), vent (exhaust open), decided every tick from the pressure predicted
// for the moment the command acts (model/pressure_regulator.hpp: observer, learnt valve
// flow scales, predictor over the valve delay, minimum pulse, band). Drives the valves
// (valves, switches, safe_state and min_pulse: pneuma/model/valve_outputs.hpp); a fault,
// or a reference or measurement that is not finite, puts them in the safe state. p is
// sensors.pressure's or rig.serial's gauge pressure. The predictor's chamber and valve
// parameters are nominal, not the plant's: the default volume is the default muscle at
// 10 % contraction plus 5 cm³. A pulse counts as two switches. In contact (the judger's
// flag) the band is deadband_contact: the contact force follows the pressures at the
// environment's stiffness, so the free-space band would be a force error of its own,
// while a held contact asks for few corrections (DESIGN.md §7, the floor).
#include <cmath>

#include "blocks.hpp"
#include "pneuma/model/valve_outputs.hpp"
#include "pneumatic/model/pressure_regulator.hpp"

namespace pneuma::pneumatic {

namespace {

class PressureBlock final : public Block {
 public:
  void configure(Config& c) override {
    RegulatorParams p;
    const double tick = c.period_s();
    p.tick_s = tick;
    const double delay = c.real("valve_delay", {.def = 0.010, .unit = "s", .min = 0.0, .max = 0.1,
                                                .doc = "valve response (open and close), whole ticks"});
    p.min_pulse_ticks = model::read_min_pulse(c, 0.003);
    p.volume_m3 = c.real("volume", {.def = p.volume_m3, .unit = "m^3", .min = 1e-7, .max = 1e-2,
                                    .doc = "nominal chamber volume (muscle + dead volume)"});
    p.deadband_pa = c.real("deadband", {.def = p.deadband_pa, .unit = "Pa", .min = 0.0, .max = 1e5,
                                        .doc = "error below which the valves hold"});
    deadband_contact_ = c.real("deadband_contact", {.def = p.deadband_pa, .unit = "Pa", .min = 0.0, .max = 1e5,
                                                    .doc = "the same while in contact (default: deadband)"});
    p.observer_gain =
        c.real("observer_gain",
               {.def = p.observer_gain, .max = 1.0, .above = 0.0, .doc = "weight of the measurement per tick"});
    p.learn_rate = c.real("learn_rate", {.def = p.learn_rate, .min = 0.0, .max = 0.5,
                                         .doc = "per-tick step of the valves' flow-scale estimate (0: the model's flow as given)"});
    p.inlet.conductance = c.real("valve_conductance", {.def = p.inlet.conductance, .unit = "m^3/(s*Pa)",
                                                       .min = 1e-12, .max = 1e-6, .doc = "ISO 6358 C of the model"});
    p.inlet.critical_ratio = c.real("valve_critical_ratio", {.def = p.inlet.critical_ratio, .min = 0.0, .max = 0.95,
                                                             .doc = "ISO 6358 b of the model"});
    p.exhaust = p.inlet;
    p.gas.supply_gauge_pa = c.real("supply_gauge", {.def = p.gas.supply_gauge_pa, .unit = "Pa", .min = 0.0,
                                                    .max = 10e5, .doc = "supply pressure, gauge"});
    p.gas.atmosphere_pa = c.real("atmosphere", {.def = p.gas.atmosphere_pa, .unit = "Pa", .min = 5e4, .max = 1.2e5,
                                                .doc = "ambient pressure, absolute"});
    p.gas.temperature_k = c.real("temperature", {.def = p.gas.temperature_k, .unit = "K", .min = 200.0, .max = 400.0,
                                                 .doc = "gas temperature"});
    p.gas.n_fill = c.real("n_fill", {.def = p.gas.n_fill, .min = 1.0, .max = 1.4, .doc = "polytropic exponent, filling"});
    p.gas.n_exhaust = c.real("n_exhaust", {.def = p.gas.n_exhaust, .min = 1.0, .max = 1.4,
                                           .doc = "polytropic exponent, exhausting"});
    p.delay_ticks = model::whole_periods(c, "valve_delay", delay);
    if (p.delay_ticks > ChamberRegulator::kMaxDelay) c.error("parameter 'valve_delay' must be at most 100 periods");
    if (p.min_pulse_ticks < 1) c.error("parameter 'min_pulse' must be at least one period of the block");
    deadband_ = p.deadband_pa;
    for (auto& r : regulators_) r.configure(p);
    c.input("p_ref", p_ref_, {.size = 4, .unit = "Pa", .doc = "reference pressures m1 … m4, gauge"});
    c.input("p", p_, {.size = 4, .unit = "Pa", .doc = "measured pressures m1 … m4, gauge"});
    c.input("contact", contact_, {.doc = "in contact (impedance.judger): selects deadband_contact"});
    out_.configure(c);
    c.output("estimate", estimate_, {.size = 4, .unit = "Pa", .doc = "observer's pressures, gauge"});
  }
  void activate() override {
    for (auto& r : regulators_) r.reset(0.0);
    out_.reset();
  }
  void step(const Tick&) override {
    if (out_.faulted()) return out_.write({});
    model::Valves v{};
    const double band = *contact_ ? deadband_contact_ : deadband_;
    for (int i = 0; i < 4; ++i) {
      if (!std::isfinite(p_ref_[i]) || !std::isfinite(p_[i])) {
        fault("pneumatic.pressure: a reference or a measured pressure is not finite");
        return out_.enter_safe_state();
      }
      const ValveMode m = regulators_[i].step(p_ref_[i], p_[i], band);
      v[2 * i] = m == ValveMode::fill;
      v[2 * i + 1] = m == ValveMode::vent;
      estimate_[i] = regulators_[i].estimate();
    }
    out_.write(v);
  }
  void on_fault(const char*) noexcept override { out_.enter_safe_state(); }

 private:

  std::array<ChamberRegulator, 4> regulators_;
  model::ValveOutputs out_;
  Input<double> p_ref_, p_;
  Input<bool> contact_;
  Output<double> estimate_;
  double deadband_ = 0.0, deadband_contact_ = 0.0;
};

}  // namespace

void register_pressure(Registry& r) {
  r.add<PressureBlock>("pressure", "per-muscle pressure regulators: fill, hold, vent with delay prediction");
}

}  // namespace pneuma::pneumatic
