// pneumatic.angle — θ_r to the four muscle pressure references: per axis, feedforward
// (inertia, viscous, dry friction, gravity) + PID on the angle, turned into the
// antagonistic pair's pressures by the inverse static muscle model at θ_r
// (model/angle_controller.hpp, pneuma/model/antagonist.hpp; docs/DESIGN.md §7). The outer
// loop of the cascade; pneumatic.pressure closes the inner one.
//   τ = J θ̈_r + b θ̇_r + τ_dry sat(θ̇_r/ω_s) − τ_g(θ_r) + K_p e + K_i ∫e + K_d ė,  e = θ_r − θ
//   p_lo = p̄ − Δ, p_hi = p̄ + Δ,  Δ = (τ − p̄(c_lo + c_hi)) / (c_hi − c_lo)  at θ_r
// In contact (the judger's flag) the *_contact gains apply and the motion feedforward fades
// out: with eq. 7's x_r = x − Δx' the PID then acts on −Δx'/R, a force loop whose crossover
// is ki_contact·(dV/dF_e)/(K_d R²); scale the contact gains with K_d to keep it.
// The joint, muscle and geometry parameters are read by pneuma/model/wrist_params.hpp, as
// plant.wrist reads them, but as a nominal model: braid_feedforward stays below the plant's
// braid_friction, since a friction that vanishes at contact must not be over-compensated.
// p_ref is m1 … m4 (muscle 2 raises θ_X, muscle 4 raises θ_Y).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "blocks.hpp"
#include "pneuma/model/geometry.hpp"
#include "pneuma/model/wrist_params.hpp"
#include "pneumatic/model/angle_controller.hpp"

namespace pneuma::pneumatic {

namespace {

PidGains read_gains(Config& c, const std::string& suffix, const std::string& when, const PidGains& def) {
  PidGains g;
  g.kp = c.real("kp" + suffix, {.def = def.kp, .unit = "N*m/rad", .min = 0.0, .max = 1000.0, .doc = "proportional gain " + when});
  g.ki = c.real("ki" + suffix, {.def = def.ki, .unit = "N*m/(rad*s)", .min = 0.0, .max = 1e5, .doc = "integral gain " + when});
  g.kd = c.real("kd" + suffix, {.def = def.kd, .unit = "N*m*s/rad", .min = 0.0, .max = 10.0, .doc = "derivative gain " + when});
  return g;
}

class AngleBlock final : public Block {
 public:
  void configure(Config& c) override {
    AngleLoopParams p;
    p.tick_s = c.period_s();
    p.free = read_gains(c, "", "in free space", p.free);
    p.contact = read_gains(c, "_contact", "while in contact", p.contact);
    p.i_limit = c.real("i_limit", {.def = p.i_limit, .unit = "N*m", .min = 0.0, .max = 100.0,
                                   .doc = "bound on the integral term's torque"});
    p.i_band = c.real("i_band", {.def = p.i_band, .unit = "rad", .min = 0.0, .max = 3.2,
                                 .doc = "the integral runs only while |θ_r − θ| is below this"});
    p.derivative_hz = c.real("derivative_cutoff", {.def = p.derivative_hz, .unit = "Hz", .min = 0.1, .max = 500.0,
                                                   .doc = "first-order filter on the error's derivative"});
    p.reference_hz = c.real("reference_cutoff", {.def = p.reference_hz, .unit = "Hz", .min = 0.1, .max = 500.0,
                                                 .doc = "filter that differentiates θ_r for the feedforward"});
    p.p_mean = c.real("p_mean", {.def = p.p_mean, .unit = "Pa", .min = 0.0, .max = 10e5, .doc = "co-contraction, gauge"});
    p.p_min = c.real("p_min", {.def = p.p_min, .unit = "Pa", .min = 0.0, .max = 10e5, .doc = "lowest reference, gauge"});
    p.p_max = c.real("p_max", {.def = p.p_max, .unit = "Pa", .min = 0.0, .max = 10e5, .doc = "highest reference, gauge"});
    model::JointParams joint;
    model::read_joint_dynamics(c, joint);  // the controller's model of the plant's joint
    p.inertia = joint.inertia_kgm2;
    p.viscous = joint.viscous_nms;
    p.coulomb = joint.coulomb_nm;
    p.friction_speed = joint.friction_speed_rad_s;
    mass_ = joint.mass_kg;
    com_ = joint.com_m;
    gravity_ = joint.gravity;
    lever_ = joint.lever_m;
    p.contact_fade = c.real("contact_fade", {.def = p.contact_fade, .unit = "s", .min = 0.0, .max = 1.0,
                                             .doc = "time constant of the motion feedforward's fade at contact"});
    model::WristStatics statics = model::read_wrist_statics(c);
    model::MuscleParams& m = statics.muscle;
    m.braid_friction = c.real("braid_feedforward", {.def = 0.2, .min = 0.0, .max = 1.0,
                                                    .doc = "the braid friction the feedforward compensates, as a fraction "
                                                           "of π r0² p_g (two thirds of the plant's braid_friction)"});
    const model::WristGeometry& geo = statics.geometry;
    c.require("p_min <= p_mean <= p_max");
    axes_[0].configure(p, model::AntagonistPair(m, geo.r_x_m, geo.l0_m[0], geo.l0_m[1], geo.precontraction));
    axes_[1].configure(p, model::AntagonistPair(m, geo.r_y_m, geo.l0_m[2], geo.l0_m[3], geo.precontraction));
    c.input("theta_ref", ref_, {.size = 2, .unit = "rad", .doc = "reference angles θ_r"});
    c.input("theta", theta_, {.size = 2, .unit = "rad", .doc = "measured angles θ"});
    c.input("contact", contact_, {.doc = "in contact (impedance.judger): selects the *_contact gains"});
    c.output("p_ref", p_ref_, {.size = 4, .unit = "Pa", .doc = "pressure references m1 … m4, gauge"});
    c.output("torque", torque_, {.size = 2, .unit = "N*m", .doc = "torque asked of each pair"});
    c.output("saturated", saturated_, {.size = 2, .doc = "the asked torque was out of reach"});
    c.state("x_axis", axes_[0].state(), "θ_X loop: reference filter θ, θ̇; filtered ė; e(k−1); K_i∫e; started");
    c.state("y_axis", axes_[1].state(), "θ_Y loop");
  }
  void activate() override {
    for (auto& a : axes_) a.reset();
  }
  void step(const Tick&) override {
    const double sx = std::sin(ref_[0]), cx = std::cos(ref_[0]), sy = std::sin(ref_[1]), cy = std::cos(ref_[1]);
    const model::EndEffector ee = model::end_effector(sx, cx, sy, cy, lever_);
    const model::Vec2 tau_g = (mass_ * com_ / lever_) * (ee.jac.transpose() * gravity_);
    for (int a = 0; a < 2; ++a) {
      const AxisCommand cmd = axes_[a].step(ref_[a], theta_[a], tau_g[a], *contact_);
      p_ref_[2 * a] = cmd.p.lo;
      p_ref_[2 * a + 1] = cmd.p.hi;
      torque_[a] = cmd.torque;
      saturated_[a] = cmd.p.saturated;
    }
  }

 private:
  std::array<AxisController, 2> axes_;
  double mass_ = 0.3, com_ = 0.06, lever_ = 0.1;
  model::Vec3 gravity_{0.0, 0.0, -9.81};
  Input<double> ref_, theta_;
  Input<bool> contact_;
  Output<double> p_ref_, torque_;
  Output<bool> saturated_;
};

}  // namespace

void register_angle(Registry& r) {
  r.add<AngleBlock>("angle", "θ_r → muscle pressure references: feedforward + PID through the inverse static model");
}

}  // namespace pneuma::pneumatic
