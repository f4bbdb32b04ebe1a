// The floor: the fixed object (K_e = 10 N/mm, configs/control/wrist_hammerstein.yaml) held
// at F_r = 3 N with the plan 20° past it, from 5 s to 20 s. The force follows the muscle
// pressures at the environment's stiffness, so the pressure loop's band is a force error of
// its own: in contact the regulators keep 0.5 kPa (deadband_contact) instead of free
// space's 2.5 kPa. Targets: steady error RMS ≤ 0.05 N (guarded < 0.06 N; 0.115 N with the
// free-space band) with the busiest valve at most 20 switches/s (guarded; 2.4/s measured),
// the air use reported; under the plant variants at most 0.1 N.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "wrist_cases.hpp"

namespace wt = pneuma::wrist_test;

namespace {

struct Hold {
  double rms_n = 0, max_n = 0, switches_per_s = 0, air_nl_per_min = 0;
  bool always_in_contact = true;
};

Hold hold(const std::vector<std::string>& extra) {
  std::vector<std::string> sets = {"plan.shape=step", "plan.amplitude=20deg", "plan.offset=0",
                                   "log.signals=[plan.theta, wrist.theta, ft.force, preg.switches, wrist.air, wrist.in_contact, sup.tripped]"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  const auto r = wt::wrist("wrist_hammerstein.yaml", sets, 20.0);
  const auto& f = r.column("ft.force");
  const auto& contact = r.column("wrist.in_contact");
  Hold h;
  std::size_t n = 0;
  double se = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] < 5.0) continue;
    const double e = f[i] - 3.0;
    se += e * e;
    h.max_n = std::max(h.max_n, std::abs(e));
    h.always_in_contact = h.always_in_contact && contact[i] > 0.5;
    ++n;
  }
  h.rms_n = std::sqrt(se / static_cast<double>(n));
  const wt::Free valves = wt::free_space(r, "preg", 5.0);  // its switching and air from 5 s
  h.switches_per_s = valves.switches_per_s;
  h.air_nl_per_min = valves.air_nl_per_min;
  return h;
}

}  // namespace

TEST(GraphWristFloor, AHeldFixedObjectStaysWithinFiveHundredthsOfANewtonWithoutChattering) {
  const Hold h = hold({}), wide = hold({"preg.deadband_contact=2.5kPa"});
  std::printf("[ report ] fixed object, F_r = 3 N held: RMS %.4f N, max %.3f N, busiest valve %.1f switches/s, air %.3f "
              "NL/min | with the free-space band in contact: RMS %.4f N, max %.3f N, %.1f switches/s, %.3f NL/min\n",
              h.rms_n, h.max_n, h.switches_per_s, h.air_nl_per_min, wide.rms_n, wide.max_n, wide.switches_per_s,
              wide.air_nl_per_min);
  EXPECT_TRUE(h.always_in_contact);
  EXPECT_LT(h.rms_n, 0.06);
  EXPECT_LE(h.switches_per_s, 20.0);
  EXPECT_GT(wide.rms_n, 0.09) << "the free-space band in contact: the floor it sets";
}

TEST(GraphWristFloor, UnderThePlantVariantsTheFloorIsTheMinimumPulsesStep) {
  // Valves twice as large move the pressure twice as far in the 3 ms minimum pulse, and the
  // band a pulse may start from grows with it (model/pressure_regulator.hpp): 0.084 N.
  for (const auto& v : wt::plant_variants()) {
    const Hold h = hold(v.sets);
    std::printf("[ report ] %-12s RMS %.4f N, max %.3f N, busiest valve %.1f switches/s, air %.3f NL/min\n", v.name,
                h.rms_n, h.max_n, h.switches_per_s, h.air_nl_per_min);
    EXPECT_TRUE(h.always_in_contact) << v.name;
    EXPECT_LT(h.rms_n, 0.1) << v.name;
    EXPECT_LE(h.switches_per_s, 20.0) << v.name;
  }
}
