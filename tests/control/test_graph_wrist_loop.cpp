// The contact loop's margins on the wrist (configs/control/wrist_hammerstein.yaml: the
// working HA on the cascade), measured as docs/REPRODUCTION.md measures them: the loop
// broken at imp.force (ft.force + d), a 12-line multisine of 1 N peak over 0.3–30 Hz, 16
// periods after 5 s in contact, F_r = 3 N, the plan 30° past the object, wander off.
// Measured: crossover 9.9 / 7.9 / 9.9 / 8.6 rad/s, phase margin 73 / 44 / 65 / 50° (fixed,
// ball, box, tong), gain margin 25 / – / 30 / 28 dB. Guarded: phase margin ≥ 65 / 40 / 58 /
// 45°, gain margin ≥ 20 dB where a phase crossover is measured, crossover ≥ 7 rad/s; with
// the free-space pressure band in contact the loop had 57 / 33 / 52 / 39°.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "pneuma/analysis/freqresp_graph.hpp"
#include "wrist_cases.hpp"

namespace an = pneuma::analysis;

namespace {

an::FreqRespResult measure(const std::string& env, const std::vector<std::string>& extra = {}) {
  an::FreqRespOptions o;
  o.graph = pneuma::wrist_test::config("wrist_hammerstein.yaml");
  o.sets = {"wrist.env=" + env, "wrist.env_wander_std=0", "plan.shape=step", "plan.amplitude=30deg",
            "plan.offset=0", "blocks.imp.inputs.force_ref=3"};
  o.sets.insert(o.sets.end(), extra.begin(), extra.end());
  o.inject = "imp.force";
  o.amplitude = 1.0;
  o.f_min_hz = 0.3;
  o.f_max_hz = 30.0;
  o.lines = 12;
  o.periods = 16;
  o.start_s = 5.0;
  return an::measure_freqresp(o);
}

}  // namespace

TEST(GraphWristLoop, TheContactLoopKeepsItsMarginsOnEveryObject) {
  struct Case {
    const char* env;
    double min_pm_deg;
  };
  for (const Case& c : {Case{"paper_fixed", 65.0}, Case{"rubber_ball", 40.0}, Case{"plastic_box", 58.0},
                        Case{"tong", 45.0}}) {
    const an::FreqRespResult r = measure(c.env);
    ASSERT_FALSE(r.faulted) << c.env << ": " << r.reason;
    ASSERT_TRUE(r.margins && r.margins->phase_margin) << c.env;
    const auto& pm = *r.margins->phase_margin;
    const auto& gm = r.margins->gain_margin;
    std::printf("[ report ] %-11s crossover %.2f rad/s, phase margin %.1f deg, gain margin %s\n", c.env, pm.omega_rad_s,
                pm.phase_margin_deg, gm ? (std::to_string(gm->gain_margin_db) + " dB").c_str() : "none in the band");
    EXPECT_GE(pm.phase_margin_deg, c.min_pm_deg) << c.env;
    EXPECT_GE(pm.omega_rad_s, 7.0) << c.env;
    if (gm) {
      EXPECT_GE(gm->gain_margin_db, 20.0) << c.env;
    }
  }
}

TEST(GraphWristLoop, TheFreeSpacePressureBandInContactCostsPhaseMargin) {
  const an::FreqRespResult narrow = measure("paper_fixed"), wide = measure("paper_fixed", {"preg.deadband_contact=2.5kPa"});
  ASSERT_TRUE(narrow.margins && narrow.margins->phase_margin && wide.margins && wide.margins->phase_margin);
  std::printf("[ report ] fixed object: phase margin %.1f deg with 0.5 kPa in contact, %.1f deg with 2.5 kPa\n",
              narrow.margins->phase_margin->phase_margin_deg, wide.margins->phase_margin->phase_margin_deg);
  EXPECT_GT(narrow.margins->phase_margin->phase_margin_deg, wide.margins->phase_margin->phase_margin_deg + 10.0);
}
