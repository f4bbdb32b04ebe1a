// A frequency response on a grid: the common result of every estimator and the input of
// the margin analysis and the reports. Frequencies in Hz (ω = 2πf in rad/s on request);
// h is the complex ratio output/input at f, i.e. H(e^{jωT}) for a sampled system.
#pragma once

#include <complex>
#include <cstddef>
#include <numbers>
#include <vector>

namespace pneuma::analysis {

inline double omega_rad_s(double f_hz) { return 2.0 * std::numbers::pi * f_hz; }
inline double hz_from_rad_s(double omega_rad_s) { return omega_rad_s / (2.0 * std::numbers::pi); }

struct FrequencyResponse {
  std::vector<double> f_hz;                 ///< strictly increasing, > 0
  std::vector<std::complex<double>> h;      ///< H at each f_hz
  std::vector<double> coherence;            ///< γ² in [0, 1]; empty = not applicable (a model)
  std::vector<double> variance;             ///< E|Ĥ − H|² (complex variance); empty = not estimated

  std::size_t size() const { return f_hz.size(); }
  double omega_rad_s(std::size_t i) const { return analysis::omega_rad_s(f_hz[i]); }
  double gain(std::size_t i) const { return std::abs(h[i]); }
  double gain_db(std::size_t i) const;
  /// Principal value in (−180°, 180°]; see phase.hpp for the unwrapped phase.
  double phase_deg(std::size_t i) const;
  /// Coherence at i, 1 where the response carries none.
  double coherence_at(std::size_t i) const { return coherence.empty() ? 1.0 : coherence[i]; }

  /// Throws std::invalid_argument when the sizes disagree or f_hz is not strictly increasing and positive.
  void validate() const;
};

/// The points of r with f_min_hz ≤ f ≤ f_max_hz.
FrequencyResponse restrict_band(const FrequencyResponse& r, double f_min_hz, double f_max_hz);

/// The response of `model` (any callable f_hz → complex) at each of f_hz, without coherence.
template <class Model>
FrequencyResponse evaluate_on_grid(const std::vector<double>& f_hz, Model&& model) {
  FrequencyResponse r;
  r.f_hz = f_hz;
  r.h.reserve(f_hz.size());
  for (double f : f_hz) r.h.push_back(model(f));
  return r;
}

}  // namespace pneuma::analysis
