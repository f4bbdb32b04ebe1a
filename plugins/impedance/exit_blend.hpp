// Bumpless return of x_r to the plan after a contact (working mode), part of the control
// law and not of its block: eq. 7 switches x_r from x − Δx' to x_p when the judger
// releases, which after a surface was lost can lie far beyond it; the offset x_r − x_p
// is then walked back to zero by at most `step_m` per run of the block (exit_speed ·
// period), so that a surface still there is met at that speed rather than under a
// position step. Inside a contact, or with step_m = 0 (mode paper), x_r passes through.
#pragma once

#include <algorithm>
#include <array>

namespace pneuma::impedance {

struct ExitBlend {
  double step_m = 0.0;  ///< exit_speed · period; 0: off
  /// [offset of x_r from x_p (m), in contact last run (0/1), x_r last run (m)]
  std::array<double, 3> state{};

  void reset() noexcept { state.fill(0.0); }
  /// The x_r to command for eq. 7's `x_r` this run.
  double apply(double x_r, bool in_contact) noexcept {
    double xr = x_r;
    if (in_contact || step_m <= 0.0) {
      state[0] = 0.0;
    } else {
      if (state[1] != 0.0) state[0] = state[2] - x_r;  // the jump eq. 7 makes at the exit
      state[0] -= std::clamp(state[0], -step_m, step_m);
      xr += state[0];
    }
    state[1] = in_contact ? 1.0 : 0.0;
    state[2] = xr;
    return xr;
  }
};

}  // namespace pneuma::impedance
