// One tick of an impedance controller along its contact axis.
#pragma once

namespace pneuma::impedance {

struct StepResult {
  double x_r = 0.0;  ///< reference, m
  double dx = 0.0;   ///< Δx', m
  double fe = 0.0;   ///< F_e = F − F_r, N
};

}  // namespace pneuma::impedance
