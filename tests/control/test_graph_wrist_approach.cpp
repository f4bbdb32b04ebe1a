// The guarded approach on the simulated wrist (configs/control/wrist_approach.yaml): the
// experiment's square wave steps the plan 15° past a hand-held object whose place the
// controller does not know. At the graph's 20 mm/s the first contact's peak (the
// reproduction's impact: the largest F within 0.5 s of it) stays within F_r + 2 N on the
// ball, the box and the tong, F_r = 1, 3, 5 N, wander on, two seeds (guarded: + 2.5 N);
// without the guard the same cases are hit with 7-11 N. What it costs: the first contact
// comes at 1.2-1.4 s instead of 0.22 s (guarded: before 1.6 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "wrist_cases.hpp"

namespace wt = pneuma::wrist_test;

namespace {

wt::Contact run(const std::string& env, double fr, int seed, bool guarded) {
  std::vector<std::string> sets = {"wrist.env=" + env, "blocks.imp.inputs.force_ref=" + std::to_string(fr),
                                   "seed=" + std::to_string(seed), wt::kContactLog};
  if (!guarded) sets.push_back("imp.approach_speed=0");
  return wt::contact(wt::wrist("wrist_approach.yaml", sets, 4.0), fr);
}

}  // namespace

TEST(GraphWristApproach, TheFirstContactWithAnUnknownHandHeldObjectStaysWithinTwoNewtonsOverTheReference) {
  double unguarded_worst = 0.0;
  for (const char* env : {"rubber_ball", "plastic_box", "tong"})
    for (double fr : {1.0, 3.0, 5.0})
      for (int seed : {1, 2}) {
        const wt::Contact g = run(env, fr, seed, true), u = run(env, fr, seed, false);
        std::printf("[ report ] %-11s F_r = %.0f N, seed %d: guarded impact %.2f N at %.3f s | unguarded %.2f N at %.3f s\n",
                    env, fr, seed, g.m.impact_peak_n, g.m.first_contact_s, u.m.impact_peak_n, u.m.first_contact_s);
        EXPECT_LT(g.m.impact_peak_n, fr + 2.5) << env << " " << fr << " " << seed;
        EXPECT_LT(g.m.first_contact_s, 1.6) << env << " " << fr << " " << seed;
        EXPECT_FALSE(g.tripped) << env << " " << fr << " " << seed;
        unguarded_worst = std::max(unguarded_worst, u.m.impact_peak_n - fr);
      }
  EXPECT_GT(unguarded_worst, 8.0) << "unguarded, the plan's step hits the objects";
}
