// What the impedance blocks share: the reading of mode/law/axis/direction/length_unit
// and the common ports. Ports carry SI (m, N); x_p, x and x_r are arc lengths s = R θ
// per axis [s_X, s_Y] (DESIGN.md §4.10, from kinematics.forward); the contact acts
// along one axis, the other passes x_r = x_p through.
// Leaving contact (working mode): x_r returns to the plan at no more than exit_speed
// (impedance/exit_blend.hpp); approaching a surface, x_r moves towards it at no more than
// approach_speed where one may be (impedance/approach_guard.hpp).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "pneuma/block.hpp"
#include "impedance/approach_guard.hpp"
#include "impedance/exit_blend.hpp"
#include "impedance/reference_law.hpp"
#include "impedance/step_result.hpp"

namespace pneuma::impedance {

struct ImpedancePorts {
  Input<double> x_p, x, force, force_ref;
  Input<bool> contact;
  Output<double> x_r, dx, force_error;
  int axis = 1;
  ExitBlend exit;  ///< step_m = exit_speed · period; 0: x_r = x_p at once (mode paper)
  ApproachGuard approach;  ///< speed 0: off (the default, and mode paper)

  void declare(Config& c) {
    c.input("x_p", x_p, {.size = 2, .unit = "m", .doc = "planned arc lengths [s_X, s_Y] (R θ_p)"});
    c.input("x", x, {.size = 2, .unit = "m", .doc = "measured arc lengths [s_X, s_Y] (R θ)"});
    c.input("force", force, {.unit = "N", .doc = "contact force F >= 0 (F/T sensor)"});
    c.input("force_ref", force_ref, {.unit = "N", .doc = "desired contact force F_r"});
    c.input("contact", contact, {.doc = "contact judger's decision (eq. 7's switch)"});
    c.output("x_r", x_r, {.size = 2, .unit = "m", .doc = "reference arc lengths for the inner loop"});
    c.output("dx", dx, {.unit = "m", .doc = "position correction Δx' along the contact axis"});
    c.output("force_error", force_error, {.unit = "N", .doc = "F_e = F − F_r"});
    c.state("exit_blend", exit.state, "x_r − x_p after contact (m), in contact last tick, x_r last tick (m)");
    c.state("approach", approach.state,
            "x_r last tick (m), a contact point is known, where the last contact began (m), in contact last tick, started");
  }
  void reset() noexcept {
    exit.reset();
    approach.reset();
  }
  void write(const StepResult& r, bool in_contact) noexcept {
    const double xr = approach.apply(exit.apply(r.x_r, in_contact), x[axis], in_contact);
    x_r[0] = x_p[0];
    x_r[1] = x_p[1];
    x_r[axis] = xr;
    dx = r.dx;
    force_error = r.fe;
  }
};

/// Reads the settings every impedance block has; `default_unit` is "m" or "mm".
inline ImpedanceSettings read_settings(Config& c, ImpedancePorts& ports, const char* default_unit) {
  ImpedanceSettings s;
  s.mode = c.choice("mode", {.def = "working", .choices = {"working", "paper"},
                             .doc = "paper: the equations as printed; working: DESIGN.md §4 reading"}) == "paper"
               ? Mode::paper
               : Mode::working;
  s.law = c.choice("law", {.def = "measured", .choices = {"measured", "planned"},
                           .doc = "eq. 7: x_r = x − Δx' (measured) or classic x_p − Δx' (planned)"}) == "planned"
              ? ReferenceLaw::planned
              : ReferenceLaw::measured;
  ports.axis = static_cast<int>(c.integer("axis", {.def = 1, .min = 0, .max = 1,
                                                   .doc = "contact axis: 0 = θ_X, 1 = θ_Y"}));
  s.direction = static_cast<double>(c.integer(
      "direction", {.def = 1, .min = -1, .max = 1, .doc = "+1: pushing along +s raises F; −1: along −s"}));
  if (s.direction == 0.0) c.error("parameter 'direction' must be +1 or -1");
  const double exit_speed = c.real("exit_speed", {.def = 0.01, .unit = "m/s", .min = 0.0, .max = 10.0,
                                                  .doc = "working: how fast x_r may return to the plan after contact (0: at once)"});
  ports.exit.step_m = s.mode == Mode::working ? exit_speed * c.period_s() : 0.0;
  const double approach_speed = c.real(
      "approach_speed", {.def = 0.0, .unit = "m/s", .min = 0.0, .max = 10.0,
                         .doc = "working: how fast x_r may move towards a surface where one may be (0: off); the impact "
                                "over the quasi-static force is about approach_speed·√(k μ) (DESIGN.md §7)"});
  ports.approach.zone_m = c.real("approach_zone", {.def = 0.005, .unit = "m", .min = 0.0, .max = 1.0,
                                                   .doc = "after a contact: within this distance of where it began, "
                                                          "x_r approaches at approach_speed"});
  ports.approach.decel_m_s2 = c.real(
      "approach_deceleration", {.def = 1.0, .unit = "m/s^2", .min = 0.0, .max = 1e3,
                                .doc = "after a contact: outside the zone, x_r approaches at no more than "
                                       "√(approach_speed² + 2 a d), d the distance to the zone (0: unbounded)"});
  ports.approach.speed_m_s = s.mode == Mode::working ? approach_speed : 0.0;
  ports.approach.period_s = c.period_s();
  ports.approach.direction = s.direction;
  s.length_scale = c.choice("length_unit", {.def = default_unit, .choices = {"m", "mm"},
                                            .doc = "length unit of the internal arithmetic (ports stay SI)"}) == "mm"
                       ? 1000.0
                       : 1.0;
  return s;
}

/// One tick of an impedance model on its ports; keeps Δx' (m) in `dx_m` for handover.
template <class Model>
void step_on_ports(Model& model, ImpedancePorts& p, double& dx_m) {
  const int a = p.axis;
  const StepResult r = model.step(p.x_p[a], p.x[a], *p.force, *p.force_ref, *p.contact);
  dx_m = r.dx;
  p.write(r, *p.contact);
}

/// Hot-swap from an impedance controller of another type (one without the state entry
/// `own`, which a same-type swap has already copied): start at rest at its Δx' ("dx_m").
template <class Model>
void start_from_other(Model& model, const Block& from, std::string_view own, std::size_t own_size) {
  if (from.state(own).size() == own_size) return;
  if (const auto dx = from.state("dx_m"); dx.size() == 1) model.start_from(dx[0]);
}

}  // namespace pneuma::impedance
