// Antagonistic mapping: a signed command per axis to the duties of the 8 valves.
//
// Geometry (eq. 22, model/include/pneuma/model/geometry.hpp): muscle 2 raises θ_X, muscle 4
// raises θ_Y; muscles 1 and 3 lower them. With u_a ∈ [−1, 1] (positive = increase θ_a):
//   d_agonist = clamp(c0 + g u, 0, 1),  d_antagonist = clamp(c0 − g u, 0, 1)
// and complementary PWM per muscle: inlet duty d, exhaust duty 1 − d. The chamber then
// settles where d ṁ_in(p) = (1 − d) ṁ_out(p): the mean pressure is a static function of d,
// so the plant seen by an incremental controller (MFAC) does not integrate. c0 is the
// co-contraction: the duty both muscles get at u = 0.
// Duty order: [m1 in, m1 out, m2 in, m2 out, m3 in, m3 out, m4 in, m4 out].
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace pneuma::valve_pwm {

struct Antagonist {
  double co_contraction = 0.5;
  double gain = 0.5;

  std::array<double, 8> operator()(double u_x, double u_y) const {
    std::array<double, 8> duty{};
    const double u[2] = {u_x, u_y};
    for (int a = 0; a < 2; ++a) {
      const double ua = std::isnan(u[a]) ? 0.0 : std::clamp(u[a], -1.0, 1.0);
      const double agonist = std::clamp(co_contraction + gain * ua, 0.0, 1.0);
      const double antagonist = std::clamp(co_contraction - gain * ua, 0.0, 1.0);
      const int lower = 2 * a, raise = 2 * a + 1;  // muscle indices 0..3: 1/3 lower, 2/4 raise
      duty[2 * lower] = antagonist;
      duty[2 * lower + 1] = 1.0 - antagonist;
      duty[2 * raise] = agonist;
      duty[2 * raise + 1] = 1.0 - agonist;
    }
    return duty;
  }
};

}  // namespace pneuma::valve_pwm
