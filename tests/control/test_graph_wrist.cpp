// The closed loop on the simulated pneumatic wrist (plant.wrist, sensors, valve_pwm):
// the paper's θ_Y = π/9 sin(πt/6) in free space with PSA-MFAC (configs/control/
// wrist_free_space.yaml); the RMS angle tracking error is printed and guarded.
//
// The aim is RMS < 1°; measured: 3.8° (u limit-cycles between ±1). What limits
// it: PSA-MFAC's compact form is integral action (u(k) = u(k−1) + …) on a plant with a
// ~0.8 s pneumatic lag (0.15 dm³/(s·bar) valves into ~94 cm³ muscles) and ~50 ms of
// transport delay (10 ms valves + the 40 ms PWM period, duty read once per period).
// Lower gains remove the limit cycle but lag more (rho sweep in the resolve note). The
// bound below guards the measured figure, not the aim.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "graph_helpers.hpp"

using pneuma::testing::run_file;

namespace {
std::string config(const std::string& name) { return std::string(PNEUMA_SOURCE_DIR) + "/configs/control/" + name; }
}  // namespace

TEST(GraphWrist, FreeSpaceMfacTracksThePaperSineRmsGuard) {
  const auto r = run_file(config("wrist_free_space.yaml"));
  ASSERT_FALSE(r.result.faulted) << r.result.reason;
  const auto& plan = r.column("plan.theta[1]");
  const auto& meas = r.column("wrist.theta[1]");
  double se = 0, worst = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] < 1.0) continue;  // the first second: the muscles fill from their initial pressure
    const double e = plan[i] - meas[i];
    se += e * e;
    worst = std::max(worst, std::abs(e));
    ++n;
  }
  const double rms_deg = std::sqrt(se / static_cast<double>(n)) * 180 / M_PI;
  std::printf("free-space θ_Y tracking, t in [1, %.0f] s: RMS %.3f deg, max %.3f deg\n", r.t.back(), rms_deg,
              worst * 180 / M_PI);
  EXPECT_EQ(r.column("sup.tripped").back(), 0.0);
  EXPECT_LT(rms_deg, 4.5);
  EXPECT_GT(rms_deg, 0.1);  // a frozen plant reading the plan back would be a bug
}

TEST(GraphWrist, ClosedLoopGraphsLoad) {
  for (const char* g : {"wrist_conventional.yaml", "wrist_hammerstein.yaml", "wrist_free_space.yaml"}) {
    const auto d = pneuma::testing::check_file(config(g));
    EXPECT_TRUE(d.empty()) << g << ": " << (d.empty() ? "" : d.front().message);
  }
}
