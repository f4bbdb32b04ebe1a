// Phase unwrapping that ignores unreliable points: only points with coherence ≥ a threshold
// decide the 360° branch (successive reliable points are taken to differ by less than 180°);
// the others are placed on the branch nearest their reliable neighbour.
#pragma once

#include <vector>

#include "pneuma/analysis/freqresp/frequency_response.hpp"

namespace pneuma::analysis {

struct UnwrapOptions {
  double coherence_min = 0.9;
  /// The first reliable point's phase is put in (first_phase_max_deg − 360°, first_phase_max_deg];
  /// 90° keeps a lag-type loop (integrators, delays) at its usual negative phase.
  double first_phase_max_deg = 90.0;
};

/// Unwrapped phase in degrees at every point of r.
std::vector<double> unwrap_phase_deg(const FrequencyResponse& r, const UnwrapOptions& options = {});

/// Indices of the points whose coherence is at least coherence_min.
std::vector<std::size_t> reliable_points(const FrequencyResponse& r, double coherence_min);

}  // namespace pneuma::analysis
