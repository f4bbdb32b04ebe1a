// @NAME@.admittance — a force-filtered admittance controller that can stand in for
// impedance.conventional (same ports), even hot-swapped while the graph runs.
//
//   τ_f Δẋ' + Δx' = (F − F_r) / K_d      in contact (admittance_law.hpp), Δx' = 0 outside
//   x_r = x − d·Δx' in contact, x_p outside (paper eq. 7, the measured-position reading)
//
// Stability: with an inner loop that tracks x_r as a first-order lag τ_s and an
// environment of stiffness K_e, the contact loop is τ_s τ_f s² + τ_s s + K_e/K_d = 0:
// stable for every positive τ_s, τ_f, K_e/K_d, damping ζ = ½·√(τ_s K_d / (τ_f K_e))
// (ζ = 1 at τ_s = 20 ms, τ_f = 5 ms, K_e = K_d); τ_f = 0 leaves the first-order loop
// of the conventional law. Sampled at T ≪ τ_s, τ_f the same holds.
// Inputs:  x_p double[2] m, x double[2] m (arc lengths per axis), force N, force_ref N,
//          contact bool (impedance.judger).
// Outputs: x_r double[2] m, dx m (Δx'), force_error N (F − F_r).
// Params:  K_d N/m (> 0, default 10 N/mm), tau_f s (>= 0, default 5 ms), axis 0|1
//          (default 1 = θ_Y), direction ±1 (default +1).
// Hot-swap: Δx' is the state entry "dx_m", as in pneuma's impedance blocks, so a swap
// from or to them hands it over and x_r does not jump.
#include <cmath>

#include "admittance_law.hpp"
#include "pneuma/plugin.hpp"

namespace @NAME@ {

namespace {

class Admittance final : public pneuma::Block {
 public:
  void configure(pneuma::Config& c) override {
    const double k = c.real("K_d", {.def = 1e4, .unit = "N/m", .above = 0.0, .doc = "desired stiffness"});
    const double tau = c.real("tau_f", {.def = 5e-3, .unit = "s", .min = 0.0, .max = 10.0, .doc = "force filter time constant"});
    axis_ = static_cast<int>(c.integer("axis", {.def = 1, .min = 0, .max = 1, .doc = "contact axis: 0 = θ_X, 1 = θ_Y"}));
    direction_ = static_cast<double>(c.integer("direction", {.def = 1, .min = -1, .max = 1, .doc = "+1 or -1"}));
    if (direction_ == 0.0) c.error("parameter 'direction' must be +1 or -1");
    law_ = AdmittanceLaw(k, tau, c.period_s());
    c.input("x_p", x_p_, {.size = 2, .unit = "m", .doc = "planned arc lengths"});
    c.input("x", x_, {.size = 2, .unit = "m", .doc = "measured arc lengths"});
    c.input("force", force_, {.unit = "N", .doc = "contact force F"});
    c.input("force_ref", force_ref_, {.unit = "N", .doc = "desired contact force F_r"});
    c.input("contact", contact_, {.doc = "contact judger's decision"});
    c.output("x_r", x_r_, {.size = 2, .unit = "m", .doc = "reference arc lengths"});
    c.output("dx", dx_, {.unit = "m", .doc = "position correction Δx'"});
    c.output("force_error", force_error_, {.unit = "N", .doc = "F − F_r"});
    c.state("dx_m", {&dx_m_, 1}, "Δx' (m): what a swap hands over");
  }
  void activate() override { dx_m_ = 0.0; }
  void step(const pneuma::Tick&) override {
    const double fe = *force_ - *force_ref_;
    dx_m_ = *contact_ ? law_.step(dx_m_, fe) : 0.0;
    x_r_[0] = x_p_[0];
    x_r_[1] = x_p_[1];
    if (*contact_) x_r_[axis_] = x_[axis_] - direction_ * dx_m_;
    dx_ = dx_m_;
    force_error_ = fe;
  }

 private:
  AdmittanceLaw law_{1.0, 0.0, 1.0};
  int axis_ = 1;
  double direction_ = 1.0;
  double dx_m_ = 0.0;
  pneuma::Input<double> x_p_, x_, force_, force_ref_;
  pneuma::Input<bool> contact_;
  pneuma::Output<double> x_r_, dx_, force_error_;
};

}  // namespace

}  // namespace @NAME@

PNEUMA_PLUGIN("@NAME@", "0.1.0") {
  registry.add<@NAME@::Admittance>("admittance", "force-filtered admittance: τ_f Δẋ' + Δx' = (F − F_r)/K_d, x_r = x − Δx'");
}
