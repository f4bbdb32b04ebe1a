// Pressure of a muscle chamber fed by an inlet valve from the supply and vented by an
// exhaust valve to atmosphere (DESIGN.md §5):
//
//   ṗ = (n R T / V) (ṁ_in − ṁ_out) − n (p / V) V̇
//
// polytropic with n = n_fill while the net mass flow is into the chamber and
// n = n_exhaust otherwise (also with both valves closed). The gas temperature is not a
// state: T = the supply temperature in both the flow and the pressure equations.
#pragma once

#include "pneuma/model/valve_flow.hpp"

namespace pneuma::model {

struct PneumaticParams {
  double supply_gauge_pa = 4e5;  ///< paper §V: FRL "about 4 bar" (gauge)
  double atmosphere_pa = 101325.0;
  double temperature_k = 293.15;
  double n_fill = 1.3;     ///< DESIGN §5
  double n_exhaust = 1.1;  ///< DESIGN §5
  double supply_abs() const { return supply_gauge_pa + atmosphere_pa; }
};

struct Chamber {
  ValveFlow inlet, exhaust;
  double supply_pa = 0, atmosphere_pa = 0;
  double rt = 0;  ///< R T [J/kg]
  double n_fill = 0, n_exhaust = 0;

  static Chamber make(const PneumaticParams& p, const ValveFlowParams& in, const ValveFlowParams& out) {
    Chamber c;
    c.inlet = ValveFlow::make(in, p.temperature_k);
    c.exhaust = ValveFlow::make(out, p.temperature_k);
    c.supply_pa = p.supply_abs();
    c.atmosphere_pa = p.atmosphere_pa;
    c.rt = kGasConstant * p.temperature_k;
    c.n_fill = p.n_fill;
    c.n_exhaust = p.n_exhaust;
    return c;
  }

  /// Net mass flow into the chamber [kg/s] at pressure p with the given valve states.
  double mass_flow(double p_pa, bool inlet_open, bool exhaust_open) const {
    double m = 0.0;
    if (inlet_open) m += inlet.mass_flow(supply_pa, p_pa);
    if (exhaust_open) m -= exhaust.mass_flow(p_pa, atmosphere_pa);
    return m;
  }

  /// dp/dt [Pa/s] for chamber pressure p, volume V, volume rate V̇.
  double dpdt(double p_pa, double v_m3, double vdot_m3s, bool inlet_open, bool exhaust_open) const {
    return dpdt_flow(p_pa, v_m3, vdot_m3s, mass_flow(p_pa, inlet_open, exhaust_open));
  }
  /// The same for a given net mass flow m into the chamber [kg/s].
  double dpdt_flow(double p_pa, double v_m3, double vdot_m3s, double m_kg_s) const {
    const double n = m_kg_s > 0.0 ? n_fill : n_exhaust;
    return n * (rt * m_kg_s - p_pa * vdot_m3s) / v_m3;
  }
};

}  // namespace pneuma::model
