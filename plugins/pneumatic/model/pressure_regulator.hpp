// Pressure regulation of one muscle chamber with an inlet and an exhaust on/off valve:
// three modes (fill: inlet open; hold: both shut; vent: exhaust open), chosen every tick
// from the pressure predicted for the moment the command will act.
//
// Model (the chamber of pneuma/model/chamber.hpp at a nominal volume V, the volume's own motion
// left to the observer), with a learnt scale κ of each valve's flow:
//   ṗ = f(p, s) = n R T (κ_in ṁ_in(p) s_in − κ_out ṁ_out(p) s_out) / V.
// The valves act d ticks after their command (the paper's 10 ms), so the commands of the
// last d ticks are already on their way: the regulator knows them and integrates over them.
// Per tick k (T the tick, p absolute inside, gauge at the ports):
//   innovation  r = p_m − p̂                              (what the last prediction missed)
//   learning    κ_v ← clamp(κ_v + γ r g_v / (g_v² + g_0²))  (g_v = ∂p̂/∂κ_v: the model's flow
//               through valve v since the observer forgot it; normalised gradient)
//   observer    p̂ ← p̂ + L r,  g_v ← (1 − L) g_v
//   predictor   q_0 = p̂, q_{j+1} = q_j + T f(q_j, s(k − d + j)), j < d   → q = p(k + d)
//   reference   r_ref = p_ref(k) + d·(filtered Δp_ref)      (where the reference will be)
//   decision    e = r_ref − q, δ_f = T f(q, fill) > 0, δ_v = −T f(q, vent) > 0:
//     fill → hold  when e < δ_f / 2 and the pulse is at least m ticks long
//     vent → hold  when e > −δ_v / 2 and the pulse is at least m ticks long
//     hold → fill  when e > deadband + m δ_f / 2 and the gap is at least m ticks long
//     hold → vent  when e < −(deadband + m δ_v / 2), same gap rule
//   propagate   p̂ ← p̂ + T f(p̂, s(k − d)),  g_v += its valve-v part / κ_v
// Why it converges, and why it does not hunt: while filling, e falls by about δ_f per tick
// and the pulse stops within half a tick's rise of e = 0 (likewise venting). A pulse of
// the minimum length m moves the pressure by m δ and starts only when the error exceeds
// half of that plus the deadband, so it ends inside the band on the other side of the
// reference: no limit cycle around it, and a chamber whose pressure sits inside the band
// is held with both valves shut (no switching, no air). Model errors scale each pulse's
// rise: a valve twice as large as modelled would stop every fill 10 ms of double flow too
// late and hunt; the learnt κ removes that, and the observer keeps q honest from the
// measurement. In hold the error changes only with the reference and the unmodelled
// volume motion.
#pragma once

#include <array>
#include <cstdint>

#include "pneuma/model/chamber.hpp"

namespace pneuma::pneumatic {

enum class ValveMode : std::int8_t { vent = -1, hold = 0, fill = 1 };

struct RegulatorParams {
  double tick_s = 1e-3;
  int delay_ticks = 10;      ///< valve response (open and close)
  int min_pulse_ticks = 3;   ///< shortest pulse and shortest gap a valve is given
  double volume_m3 = 9.4e-5; ///< nominal chamber volume (muscle + dead volume)
  model::ValveFlowParams inlet, exhaust;
  model::PneumaticParams gas;
  double deadband_pa = 2500.0;
  double observer_gain = 0.1;  ///< L per tick, (0, 1]
  double ref_rate_filter = 0.05;  ///< smoothing of Δp_ref per tick, (0, 1]
  double learn_rate = 0.02;       ///< γ of the flow-scale estimate per tick (0: off)
  double learn_floor_pa = 2000.0; ///< sensitivity below which the scales barely move
  double scale_min = 0.25, scale_max = 4.0;
};

/// One chamber's regulator. Pressures in Pa: gauge at the interface.
class ChamberRegulator {
 public:
  static constexpr int kMaxDelay = 100;

  void configure(const RegulatorParams& p);
  void reset(double p_gauge);
  /// One tick: the reference and the measurement in, the mode for the valves out; the band
  /// is `deadband_pa`, or the parameters' deadband.
  ValveMode step(double p_ref_gauge, double p_meas_gauge, double deadband_pa) noexcept;
  ValveMode step(double p_ref_gauge, double p_meas_gauge) noexcept { return step(p_ref_gauge, p_meas_gauge, p_.deadband_pa); }
  /// The observer's estimate (gauge) and the pressure predicted for the current command.
  double estimate() const noexcept { return p_hat_ - gas_.atmosphere_pa; }
  double predicted() const noexcept { return predicted_ - gas_.atmosphere_pa; }
  ValveMode mode() const noexcept { return mode_; }
  /// ṗ [Pa/s] of the model at absolute p in a mode.
  double rate(double p_abs, ValveMode m) const noexcept;
  /// The learnt flow scales of the inlet and the exhaust (actual / model conductance).
  double inlet_scale() const noexcept { return scale_in_; }
  double exhaust_scale() const noexcept { return scale_out_; }

 private:
  ValveMode commanded(int ticks_ago) const noexcept;

  RegulatorParams p_;
  model::Chamber chamber_;
  model::PneumaticParams gas_;
  double p_hat_ = 0.0, predicted_ = 0.0;
  double ref_prev_ = 0.0, ref_rate_ = 0.0;
  bool started_ = false;
  ValveMode mode_ = ValveMode::hold;
  int in_mode_ = 0;
  std::array<ValveMode, kMaxDelay + 1> history_{};  ///< commands of the last d ticks
  int head_ = 0;
  double scale_in_ = 1.0, scale_out_ = 1.0;  ///< κ_in, κ_out
  double g_in_ = 0.0, g_out_ = 0.0;          ///< ∂p̂/∂κ: the model's flow since the observer forgot it
};

}  // namespace pneuma::pneumatic
