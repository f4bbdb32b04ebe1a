// impedance.hammerstein — Hammerstein adaptive impedance controller, eq. (8)–(21), (26).
//
//   V_e = Ũ α, Ũ = [F_e³, F_e², F_e, 1], α = [α4, α3, α2, α1]        (eq. 8, 12; §4.4)
//   M' Δẍ' + C' Δẋ' + K' Δx' = V_e   (state form eq. 10–12, x_st = [M'Δẋ', M'Δx'],
//                                     exact discretisation at the block's period; §4.3)
//   α(k) = Proj(α(k−1) − T Γ Ũᵀ s(k))                                  (eq. 17, 20, 21)
//   x_r as in eq. (7) (law measured|planned, as impedance.conventional)
// mode paper:   s(k) by eq. (20) exactly, projection eq. (21) with closed bounds, model and
//               adaptation on every tick; Γ of eq. (26) by default.
// mode working (default): s(k) = Bᵀ P x_st / (1 + ‖Ũ‖²) with P from eq. (14), α1 = 0,
//               α2 >= alpha2_min, α4 ∈ [0, 1], α3 ∈ [0, min(10, √(3α2α4))] (a monotone
//               static map, §4.5); outside contact the element restarts from rest and α
//               is frozen or reset (param `outside`).
// Inputs:  as impedance.conventional (x_p, x double[2] m; force, force_ref N; contact bool).
// Outputs: x_r double[2] m, dx m, force_error N, alpha double[4] [α4, α3, α2, α1] (the
//          paper's panels (c)).
// Params:  K_d N/m, C_d N·s/m, M_d N·s²/m: K', C', M' > 0 (default the fast working element
//          10 N/mm, 0.06 N·s/mm, 1e-4 N·s²/mm, DESIGN §4.6; the paper's is 1 N/mm, 1 N·s/mm,
//          1 N·s²/mm); length_unit m|mm (default mm: the paper's numbers, and Γ, P are in mm
//          and N); alpha0 [α4, α3, α2, α1] (default [0, 0, 1, 0]); gamma_rule eq26|values;
//          gamma [γ1 … γ4] (values); gamma_scale >= 0 multiplies Γ (0: no adaptation);
//          alpha2_min > 0, alpha2_max (working); outside freeze|reset; axis, direction,
//          law, mode as impedance.conventional.
#include <stdexcept>

#include "block_common.hpp"
#include "blocks.hpp"
#include "hammerstein_impedance.hpp"

namespace pneuma::impedance {

namespace {

class HammersteinBlock final : public Block {
 public:
  void configure(Config& c) override {
    HammersteinSettings s;
    s.base = read_settings(c, ports_, "mm");
    const double k = c.real("K_d", {.def = 1e4, .unit = "N/m", .min = 0.0, .doc = "K' of the linear element"});
    const double d = c.real("C_d", {.def = 60.0, .unit = "N*s/m", .min = 0.0, .doc = "C' of the linear element"});
    const double m = c.real("M_d", {.def = 0.1, .unit = "N*s^2/m", .min = 0.0, .doc = "M' of the linear element"});
    const auto a0 = c.reals("alpha0", {.def = std::vector<double>{0, 0, 1, 0}, .size = 4,
                                       .doc = "initial [α4, α3, α2, α1] (eq. 12 order)"});
    const bool values = c.choice("gamma_rule", {.def = "eq26", .choices = {"eq26", "values"},
                                                .doc = "Γ from eq. 26 or from 'gamma'"}) == "values";
    const auto g = c.reals("gamma", {.def = std::vector<double>{1, 1, 1, 1}, .min = 0.0, .size = 4,
                                     .doc = "diag Γ = [γ1, γ2, γ3, γ4] (gamma_rule: values)"});
    const double gs = c.real("gamma_scale", {.def = 1.0, .min = 0.0, .doc = "Γ multiplier; 0 turns adaptation off"});
    s.bounds.alpha2_min = c.real("alpha2_min", {.def = 0.05, .min = 1e-12, .doc = "working: floor on α2"});
    s.bounds.alpha2_max = c.real("alpha2_max", {.def = 1e9, .min = 1e-12, .doc = "working: ceiling on α2"});
    s.outside = c.choice("outside", {.def = "freeze", .choices = {"freeze", "reset"},
                                     .doc = "working: α outside contact"}) == "reset"
                    ? OutsideContact::reset
                    : OutsideContact::freeze;
    ports_.declare(c);
    c.output("alpha", alpha_, {.size = 4, .doc = "static element [α4, α3, α2, α1]"});
    s.alpha0 = Vector4(a0[0], a0[1], a0[2], a0[3]);
    if (s.bounds.alpha2_max < s.bounds.alpha2_min) c.error("alpha2_max must be >= alpha2_min");
    try {
      s.gamma = gs * (values ? Vector4(g[0], g[1], g[2], g[3])
                             : HammersteinImpedance::gamma_for(m, d, k, s.base.length_scale));
      model_ = HammersteinImpedance(s, m, d, k, c.period_s());
    } catch (const std::invalid_argument& e) {
      c.error(e.what());
    }
    c.state("element", {model_.element().state().data(), 2}, "x_st = [M'Δẋ', M'Δx'] (length_unit)");
    c.state("alpha", {model_.alpha().data(), 4}, "[α4, α3, α2, α1]");
    c.state("dx_prev", {&model_.dx_prev(), 1}, "Δx'(k−1) (length_unit)");
    c.state("dx_m", {&dx_m_, 1}, "Δx' of the last tick (m): what a swap hands over");
  }
  void activate() override {
    model_.reset();
    dx_m_ = 0.0;
  }
  void step(const Tick&) override {
    step_on_ports(model_, ports_, dx_m_);
    for (int i = 0; i < 4; ++i) alpha_[i] = model_.alpha()[i];
  }
  /// Bumpless from the conventional controller (DESIGN: HA starts from its Δx' and x_r,
  /// α = α0, the conventional model): the element starts at rest at that Δx'.
  void handover(const Block& from) override { start_from_other(model_, from, "alpha", 4); }

 private:
  ImpedancePorts ports_;
  Output<double> alpha_;
  HammersteinImpedance model_;
  double dx_m_ = 0.0;
};

}  // namespace

void register_hammerstein(Registry& r) {
  r.add<HammersteinBlock>("hammerstein", "Hammerstein adaptive impedance controller, eq. 8–21 (α adapted)");
}

}  // namespace pneuma::impedance
