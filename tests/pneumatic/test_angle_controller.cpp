// pneumatic.angle's law (plugins/pneumatic/model/angle_controller.hpp), per axis:
//   τ = J θ̈_r + b θ̇_r + τ_dry sat(θ̇_r/ω_s) − τ_g + K_p e + K_i ∫e + K_d ė,  e = θ_r − θ,
// turned into pressures by the inverse static model at θ_r.
#include <gtest/gtest.h>

#include <cmath>

#include "pneumatic/model/angle_controller.hpp"

namespace model = pneuma::model;
namespace pn = pneuma::pneumatic;

namespace {

model::AntagonistPair pair() { return model::AntagonistPair(model::MuscleParams{}, 0.025, 0.17, 0.17, 0.10); }

pn::AngleLoopParams plain() {
  pn::AngleLoopParams p;
  p.inertia = p.viscous = p.coulomb = 0.0;  // no motion feedforward unless a test asks for it
  p.free = {15.0, 60.0, 0.0};
  p.contact = {8.0, 1000.0, 0.0};
  return p;
}

}  // namespace

TEST(AngleController, AtRestOnTheReferenceItAsksForTheGravityTorqueOnly) {
  pn::AxisController c;
  c.configure(plain(), pair());
  pn::AxisCommand cmd;
  for (int k = 0; k < 100; ++k) cmd = c.step(0.2, 0.2, 0.035, false);
  EXPECT_NEAR(cmd.torque, -0.035, 1e-12);
  const model::PairPressures p = pair().pressures(0.2, -0.035, 2e5, 0.2e5, 3.3e5);
  EXPECT_DOUBLE_EQ(cmd.p.lo, p.lo);
  EXPECT_DOUBLE_EQ(cmd.p.hi, p.hi);
}

TEST(AngleController, ProportionalAndIntegralOnAConstantErrorWithTheScheduledGains) {
  for (bool contact : {false, true}) {
    pn::AxisController c;
    const pn::AngleLoopParams p = plain();
    c.configure(p, pair());
    const pn::PidGains& g = contact ? p.contact : p.free;
    const double e = 0.01;  // inside the 2° integral band
    pn::AxisCommand cmd;
    for (int k = 0; k < 50; ++k) cmd = c.step(0.1 + e, 0.1, 0.0, contact);
    // 49 integrations precede the 50th command: K_i e T per tick
    EXPECT_NEAR(cmd.torque, g.kp * e + 49 * g.ki * e * 1e-3, 1e-12) << contact;
  }
}

TEST(AngleController, TheIntegralRunsOnlyInsideItsBandAndNotIntoASaturatedPair) {
  pn::AxisController c;
  pn::AngleLoopParams p = plain();
  c.configure(p, pair());
  for (int k = 0; k < 100; ++k) c.step(0.1 + 0.05, 0.1, 0.0, false);  // 2.9° > 2°: a transient
  EXPECT_EQ(c.integral(), 0.0);
  // A torque beyond reach: both pressures at their bounds; the integral does not wind up.
  p.free.kp = 100.0;
  c.configure(p, pair());
  for (int k = 0; k < 100; ++k) {
    const pn::AxisCommand cmd = c.step(0.4 + 0.03, 0.4, 0.0, false);
    ASSERT_TRUE(cmd.p.saturated);
  }
  EXPECT_EQ(c.integral(), 0.0);
}

TEST(AngleController, DryFrictionFeedforwardFollowsTheReferenceSpeedAndFadesOutInContact) {
  pn::AngleLoopParams p = plain();
  p.coulomb = 0.02;
  p.free = p.contact = {0.0, 0.0, 0.0};
  pn::AxisController c;
  c.configure(p, pair());
  // A ramp at 0.5 rad/s (past ω_s = 0.2 rad/s): once the reference filter has its speed,
  // the feedforward is τ_c + p̄ μ_b π r0² Σ|dL/dθ| at full slip.
  pn::AxisCommand cmd;
  double th = 0.0;
  for (int k = 0; k < 500; ++k) {
    th += 0.5e-3;
    cmd = c.step(th, th, 0.0, false);
  }
  const double dry = p.coulomb + p.p_mean * pair().friction_per_pa(th);
  EXPECT_NEAR(cmd.torque, dry, 1e-6);
  // In contact it decays as exp(−t/contact_fade), whatever θ_r does.
  const double at_entry = cmd.torque;
  for (int k = 1; k <= 40; ++k) cmd = c.step(th - 1e-3 * k, th, 0.0, true);
  EXPECT_NEAR(cmd.torque, at_entry * std::exp(-40e-3 / p.contact_fade), 1e-3 * at_entry);
}
