// Per-tick cost of the control chain (judger → Hammerstein impedance → inverse kinematics
// → PSA-MFAC, fed by a trajectory, forward kinematics, a one-tick stand-in plant and a
// linear environment) as a loaded YAML graph, against the same computation hand-written
// as one function calling the plugins' model code. Prints graph/hand (aim: <= 1.2).
//   bench_control [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "impedance/contact_judger.hpp"
#include "graph_fixture.hpp"
#include "impedance/hammerstein_impedance.hpp"
#include "mfac/psa_mfac.hpp"
#include "ratio_reporter.hpp"
#include "trajectory/shapes.hpp"
#include "kinematics/wrist_kinematics.hpp"

namespace {

const char* kGraph = R"(
tick: 1ms
blocks:
  plan:    {type: trajectory.joint, params: {shape: sine, amplitude: 20deg, omega: 0.5235987755982988}}
  fk_plan: {type: kinematics.forward, inputs: {theta: plan.theta}}
  plant:   {type: basic.delay, params: {size: 2}, inputs: {u: ik.theta}}
  fk:      {type: kinematics.forward, inputs: {theta: plant.y}}
  pen:     {type: basic.sum, params: {signs: "+-"}, inputs: {u1: "fk.s[1]", u2: 0.015056827277668602}}
  stiff:   {type: basic.gain, params: {k: 10000}, inputs: {u: pen.y}}
  env:     {type: basic.saturation, params: {lower: 0, upper: 1e9}, inputs: {u: stiff.y}}
  judge:   {type: impedance.judger, inputs: {force: env.y, x_p: fk_plan.s, x: fk.s, x_r: imp.x_r}}
  imp:     {type: impedance.hammerstein, params: {},
            inputs: {x_p: fk_plan.s, x: fk.s, force: env.y, force_ref: 3, contact: judge.contact}}
  ik:      {type: kinematics.inverse, inputs: {s: imp.x_r}}
  mfac:    {type: mfac.psa, inputs: {theta_ref: ik.theta, theta: plant.y}}
log: {signals: [mfac.u]}
)";

namespace imp = pneuma::impedance;
namespace kin = pneuma::kinematics;

/// The same tick, written out by hand on the model classes.
struct HandChain {
  pneuma::trajectory::ShapeParams plan{.shape = pneuma::trajectory::Shape::sine, .amplitude = 20 * M_PI / 180,
                                       .omega = M_PI / 6};
  imp::ContactJudger judger{imp::ContactJudger::Mode::working, 0.2, 0.05, 0.0, 1e-3, 100, 1.0};
  imp::HammersteinImpedance ha;
  kin::MuscleGeometry geo;
  pneuma::mfac::PsaMfac mfac[2];
  Eigen::Vector2d held{0, 0};  // the delay's state
  double x_r_prev = 0;
  bool first = true;
  std::int64_t n = 0;
  double u[2]{};

  HandChain() {
    imp::HammersteinSettings s;
    s.base.length_scale = 1000;
    ha = imp::HammersteinImpedance(s, {.m = 6.25e-4, .c = 5.0, .k = 1e4}, 1e-3);  // the block's defaults
    for (auto& m : mfac) m = pneuma::mfac::PsaMfac(pneuma::mfac::MfacParams{});
  }
  void tick() {
    const double t = static_cast<double>(n++) * 1e-3;
    const double th_p = pneuma::trajectory::evaluate(plan, t);
    const Eigen::Vector2d theta_p(0.0, th_p);
    const Eigen::Vector3d x_plan = kin::forward_position(theta_p, 0.1);
    const Eigen::Vector2d s_p = kin::arc_length(theta_p, 0.1);
    const Eigen::Vector2d theta = held;
    const Eigen::Vector3d x_meas = kin::forward_position(theta, 0.1);
    const Eigen::Vector2d s = kin::arc_length(theta, 0.1);
    const double f = std::clamp(10000 * (s[1] - 0.015056827277668602), 0.0, 1e9);
    const bool contact = judger.step(f, s_p[1], s[1], first ? s_p[1] : x_r_prev);
    const imp::StepResult r = ha.step(s_p[1], s[1], f, 3.0, contact);
    const Eigen::Vector2d s_r(s_p[0], r.x_r);
    const Eigen::Vector2d theta_r = kin::inverse_arc(s_r, 0.1);
    const Eigen::Vector4d lengths = kin::muscle_lengths(theta_r, geo);
    for (int i = 0; i < 2; ++i) u[i] = mfac[i].step(theta_r[i], theta[i]);
    held = theta_r;
    x_r_prev = r.x_r;
    first = false;
    benchmark::DoNotOptimize(x_plan);
    benchmark::DoNotOptimize(x_meas);
    benchmark::DoNotOptimize(lengths);
    benchmark::DoNotOptimize(u);
  }
};

void BM_ControlGraph(benchmark::State& state) {
  auto g = pneuma::testing::load_yaml(kGraph);
  g->activate();
  for (auto _ : state) g->tick();
  g->deactivate();
}
BENCHMARK(BM_ControlGraph);

void BM_ControlHand(benchmark::State& state) {
  HandChain h;
  for (auto _ : state) h.tick();
  benchmark::DoNotOptimize(h.u);
}
BENCHMARK(BM_ControlHand);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pneuma::bench::RatioReporter rep(std::vector<std::pair<std::string, std::string>>{{"BM_ControlGraph", "BM_ControlHand"}});
  benchmark::RunSpecifiedBenchmarks(&rep);
  benchmark::Shutdown();
  return 0;
}
