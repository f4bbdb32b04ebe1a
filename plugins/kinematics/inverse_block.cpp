// kinematics.inverse (arc lengths) and kinematics.inverse_position (end-effector
// position) — → joint angles → muscle lengths (eq. 22).
//   θ = s / R                                    (inverse)
//   θ_Y = atan2(x, z), θ_X = atan2(−y, √(x²+z²))   (inverse_position, |θ| < 90°)
//   L_i from eq. (22): working r_x for muscles 1–2, r_y for 3–4 (DESIGN §4.11);
//   mode paper: the single printed r in the cross terms.
// Inputs:  s double[2] m (inverse) or x double[3] m (inverse_position).
// Outputs: theta double[2] rad, length double[4] m (L1 … L4).
// Params:  lever m (> 0, default 100 mm); r_x, r_y m (default 25 mm); l0 double[4] m
//          (default 170 mm each: the plant's defaults, not in the paper); mode
//          working|paper; r m (paper only, default 25 mm).
#include "blocks.hpp"
#include "kinematics/wrist_kinematics.hpp"

namespace pneuma::kinematics {

namespace {

MuscleGeometry read_geometry(Config& c) {
  MuscleGeometry g;
  g.r_x = c.real("r_x", {.def = 0.025, .unit = "m", .min = 0.0, .doc = "radius of gyration about X (muscles 1–2)"});
  g.r_y = c.real("r_y", {.def = 0.025, .unit = "m", .min = 0.0, .doc = "radius of gyration about Y (muscles 3–4)"});
  const auto l0 = c.reals("l0", {.def = std::vector<double>{0.17, 0.17, 0.17, 0.17}, .unit = "m", .min = 0.0,
                                 .size = 4, .doc = "initial muscle lengths L01 … L04"});
  for (int i = 0; i < 4; ++i) g.l0[i] = l0[i];
  g.paper = c.choice("mode", {.def = "working", .choices = {"working", "paper"},
                              .doc = "paper: one r in eq. 22's cross terms"}) == "paper";
  g.r = c.real("r", {.def = 0.025, .unit = "m", .min = 0.0, .doc = "the printed r (mode paper)"});
  return g;
}

class InverseArcBlock final : public Block {
 public:
  void configure(Config& c) override {
    lever_ = c.real("lever", {.def = 0.1, .unit = "m", .above = 0.0, .doc = "joint to end effector, R"});
    g_ = read_geometry(c);
    c.input("s", s_, {.size = 2, .unit = "m", .doc = "arc lengths [s_X, s_Y]"});
    c.output("theta", theta_, {.size = 2, .unit = "rad", .doc = "[θ_X, θ_Y]"});
    c.output("length", length_, {.size = 4, .unit = "m", .doc = "muscle lengths L1 … L4 (eq. 22)"});
  }
  void step(const Tick&) override {
    const Eigen::Vector2d th = inverse_arc(Eigen::Vector2d(s_[0], s_[1]), lever_);
    const Eigen::Vector4d l = muscle_lengths(th, g_);
    for (int i = 0; i < 2; ++i) theta_[i] = th[i];
    for (int i = 0; i < 4; ++i) length_[i] = l[i];
  }

 private:
  double lever_ = 0.1;
  MuscleGeometry g_;
  Input<double> s_;
  Output<double> theta_, length_;
};

class InversePositionBlock final : public Block {
 public:
  void configure(Config& c) override {
    g_ = read_geometry(c);
    c.input("x", x_, {.size = 3, .unit = "m", .doc = "end-effector position (its direction is used)"});
    c.output("theta", theta_, {.size = 2, .unit = "rad", .doc = "[θ_X, θ_Y]"});
    c.output("length", length_, {.size = 4, .unit = "m", .doc = "muscle lengths L1 … L4 (eq. 22)"});
  }
  void step(const Tick&) override {
    const Eigen::Vector2d th = inverse_position(Eigen::Vector3d(x_[0], x_[1], x_[2]));
    const Eigen::Vector4d l = muscle_lengths(th, g_);
    for (int i = 0; i < 2; ++i) theta_[i] = th[i];
    for (int i = 0; i < 4; ++i) length_[i] = l[i];
  }

 private:
  MuscleGeometry g_;
  Input<double> x_;
  Output<double> theta_, length_;
};

}  // namespace

void register_inverse(Registry& r) {
  r.add<InverseArcBlock>("inverse", "arc lengths → joint angles → muscle lengths (eq. 22)");
  r.add<InversePositionBlock>("inverse_position", "end-effector position → joint angles → muscle lengths (eq. 22)");
}

}  // namespace pneuma::kinematics
