// What an excitation was, for the JSON summary and for the user reading it.
#pragma once

#include <cstddef>
#include <string>

namespace pneuma::analysis {

struct ExcitationSummary {
  std::string kind;                  ///< "multisine", "log_chirp", "stepped_sine"
  double f_min_hz = 0.0;             ///< lowest excited frequency (after snapping to bins or cycles)
  double f_max_hz = 0.0;             ///< highest excited frequency
  double amplitude = 0.0;            ///< in the signal's unit, as defined by amplitude_definition
  std::string amplitude_definition;  ///< e.g. "peak of the sampled signal"
  std::size_t lines = 0;             ///< excited frequencies (multisine lines, stepped-sine steps; 0 for a chirp)
  double duration_s = 0.0;           ///< whole record, settle included
  double sample_period_s = 0.0;
  std::string details;               ///< phases, periods, settle, seed …
};

}  // namespace pneuma::analysis
