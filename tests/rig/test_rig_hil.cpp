// Hardware in the loop (docs/hil.md): the firmware ELF in simavr, its valve pins driving
// plant.wrist's model, the plant's F/T, angle and pressure voltages on its ADC, rig.serial
// in lockstep (port: hil). Everything here runs in simulated time: deterministic and
// independent of the machine's load (no wall-clock figure is asserted).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "graph_fixture.hpp"
#include "rig/sim/lockstep_link.hpp"

namespace {

using HilRun = pneuma::testing::Run;
constexpr double kDeg = 3.141592653589793 / 180.0;
constexpr std::uint8_t kVent = 0xAA;

// The reproduction's figures (tools/reproduce/metrics.hpp) on the steady window: where the
// plan demands contact (θ_p,Y > 15°, the object), less the first 1 s and last 0.25 s of
// each episode; the impact peak in the first 0.5 s (the run starts in contact's direction).
struct Figures {
  double mean = 0, rms = 0, peak = 0;
};
Figures figures(const HilRun& r, const std::string& force, double force_ref, double until_s) {
  const auto& t = r.t;
  const auto& plan = r.column("plan.theta[1]");
  const auto& f = r.column(force);
  std::vector<bool> w(t.size(), false);
  for (std::size_t i = 0; i < t.size();) {
    if (!(plan[i] > 15 * kDeg)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < t.size() && plan[j] > 15 * kDeg) ++j;
    for (std::size_t k = i + 1000; k + 250 < j || (j == t.size() && k < j); ++k) w[k] = t[k] < until_s;
    i = j;
  }
  Figures g;
  double n = 0, se = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 0.5) g.peak = std::max(g.peak, f[i]);
    if (!w[i]) continue;
    g.mean += f[i];
    se += (f[i] - force_ref) * (f[i] - force_ref);
    ++n;
  }
  g.mean /= n;
  g.rms = std::sqrt(se / n);
  return g;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * (v.size() - 1) + 0.5)];
}

pneuma::LoadOptions sets(std::vector<std::string> s) {
  pneuma::LoadOptions o;
  o.sets = std::move(s);
  return o;
}

struct Case {
  const char* name;
  const char* hil;
  const char* sim;
  double force_ref;
  const char* env = "plastic_box";
};

// The experiment through the firmware against the pure simulation of the same plant
// (plant.wrist, the plastic box, its wander off in both so that the object is the same),
// 8 s: two contact episodes. Mean force and impact peak within 10 % or 0.1 N, the steady
// RMS error within 0.1 N.
void compare(const Case& c) {
  const std::string fr = "blocks.imp.inputs.force_ref=" + std::to_string(c.force_ref);
  const HilRun h = pneuma::testing::run_file(
      c.hil, 8.0, sets({fr, "blocks.rig.params.hil_wander=0", std::string("blocks.rig.params.hil_env=") + c.env}));
  const HilRun s = pneuma::testing::run_file(
      c.sim, 8.0, sets({fr, "blocks.wrist.params.env_wander_std=0", "log.signals=[plan.theta,wrist.force,ft.force]",
                        // the rig's graphs keep the free-space pressure band in contact (their
                        // transducers count 1.22 kPa): the same controller on both sides
                        "preg.deadband_contact=2.5kPa"}));
  ASSERT_FALSE(h.result.faulted) << h.result.reason;
  const Figures ht = figures(h, "rig.hil_force", c.force_ref, 8.0), st = figures(s, "wrist.force", c.force_ref, 8.0);
  const Figures hm = figures(h, "ft.force", c.force_ref, 8.0), sm = figures(s, "ft.force", c.force_ref, 8.0);
  std::printf("[hil] %s, %s, F_r = %.0f N: true force mean %.3f / %.3f N (hil / sim), steady RMS error %.3f / %.3f N, "
              "impact peak %.2f / %.2f N; measured mean %.3f / %.3f N, peak %.2f / %.2f N\n",
              c.name, c.env, c.force_ref, ht.mean, st.mean, ht.rms, st.rms, ht.peak, st.peak, hm.mean, sm.mean, hm.peak, sm.peak);
  const auto tol = [](double ref) { return std::max(0.1, 0.1 * std::abs(ref)); };
  EXPECT_NEAR(ht.mean, st.mean, tol(st.mean)) << "steady mean of the true force";
  EXPECT_NEAR(hm.mean, sm.mean, tol(sm.mean)) << "steady mean of the measured force";
  EXPECT_NEAR(ht.peak, st.peak, tol(st.peak)) << "impact peak of the true force";
  // The 10-bit F/T and angle add a little chatter (docs/hil.md: with finer front ends the
  // RMS error matches the pure simulation's to 8 mN).
  EXPECT_NEAR(ht.rms, st.rms, 0.1) << "steady RMS error of the true force";
  const auto& sup = h.column("sup.tripped");
  EXPECT_EQ(*std::max_element(sup.begin(), sup.end()), 0.0) << "the supervisor tripped";

  // The link at 1 kHz: every command answered within its tick, round trip in simulated time.
  std::vector<double> rtt(h.column("rig.rtt").begin() + 10, h.column("rig.rtt").end());
  const double med = percentile(rtt, 0.5), p99 = percentile(rtt, 0.99);
  std::printf("[hil] command -> status round trip (simulated): median %.1f us, p99 %.1f us, max %.1f us\n", med * 1e6,
              p99 * 1e6, percentile(rtt, 1.0) * 1e6);
  EXPECT_GE(med, 49 * 10e-6);  // 7-byte command + 42-byte status at 1 Mbaud: no faster
  EXPECT_LT(p99, 1e-3);        // 1 kHz carried
  EXPECT_EQ(h.column("rig.lost").back(), 0.0);
  EXPECT_EQ(h.column("rig.errors").back(), 0.0);
  const auto& age = h.column("rig.age");
  EXPECT_LE(*std::max_element(age.begin() + 1, age.end()), 0.0) << "a tick without a fresh status";
}

}  // namespace

TEST(RigHil, ConventionalFig14ForceFiguresMatchThePureSimulation) {
  compare({"conventional (Fig. 14)", "configs/rig/hil_experiment_conventional.yaml",
           "configs/paper/fig14_wrist_box_conventional.yaml", 1.0});
}

TEST(RigHil, HammersteinFig15ForceFiguresMatchThePureSimulation) {
  compare({"HA working (Fig. 15)", "configs/rig/hil_experiment_ha.yaml", "configs/paper/fig15_wrist_box_working.yaml",
           3.0});
}

// Another object (the springy tong) and force: the figures are not tuned to one case.
TEST(RigHil, ConventionalFig15TongForceFiguresMatchThePureSimulation) {
  compare({"conventional (Fig. 15)", "configs/rig/hil_experiment_conventional.yaml",
           "configs/paper/fig15_wrist_tong_conventional.yaml", 3.0, "tong"});
}
