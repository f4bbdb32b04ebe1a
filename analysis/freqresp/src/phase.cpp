#include "pneuma/analysis/freqresp/phase.hpp"

#include <cmath>
#include <numbers>

namespace pneuma::analysis {

namespace {

double to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// The representative of `principal_deg` + k·360° nearest to `target_deg`.
double nearest_branch(double principal_deg, double target_deg) {
  return principal_deg + 360.0 * std::round((target_deg - principal_deg) / 360.0);
}

}  // namespace

std::vector<std::size_t> reliable_points(const FrequencyResponse& r, double coherence_min) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double g = r.coherence_at(i);
    if (g >= coherence_min && std::isfinite(std::abs(r.h[i])) && std::abs(r.h[i]) > 0.0) idx.push_back(i);
  }
  return idx;
}

std::vector<double> unwrap_phase_deg(const FrequencyResponse& r, const UnwrapOptions& options) {
  const std::size_t n = r.size();
  std::vector<double> phase(n);
  for (std::size_t i = 0; i < n; ++i) phase[i] = to_deg(std::arg(r.h[i]));
  const std::vector<std::size_t> good = reliable_points(r, options.coherence_min);
  if (good.empty()) return phase;

  std::vector<bool> is_good(n, false);
  double previous = phase[good.front()];
  previous -= 360.0 * std::ceil((previous - options.first_phase_max_deg) / 360.0);
  for (std::size_t k = 0; k < good.size(); ++k) {
    const std::size_t i = good[k];
    phase[i] = k == 0 ? previous : nearest_branch(phase[i], previous);
    previous = phase[i];
    is_good[i] = true;
  }
  // Unreliable points follow the last reliable point before them (the first one, before it).
  double anchor = phase[good.front()];
  for (std::size_t i = 0; i < n; ++i) {
    if (is_good[i]) {
      anchor = phase[i];
      continue;
    }
    phase[i] = nearest_branch(phase[i], anchor);
  }
  return phase;
}

}  // namespace pneuma::analysis
