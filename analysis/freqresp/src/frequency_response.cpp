#include "pneuma/analysis/freqresp/frequency_response.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pneuma::analysis {

double FrequencyResponse::gain_db(std::size_t i) const { return 20.0 * std::log10(std::abs(h[i])); }

double FrequencyResponse::phase_deg(std::size_t i) const { return std::arg(h[i]) * 180.0 / std::numbers::pi; }

void FrequencyResponse::validate() const {
  const std::size_t n = f_hz.size();
  if (h.size() != n) {
    throw std::invalid_argument("FrequencyResponse: " + std::to_string(n) + " frequencies but " +
                                std::to_string(h.size()) + " values of H");
  }
  if (!coherence.empty() && coherence.size() != n) {
    throw std::invalid_argument("FrequencyResponse: " + std::to_string(n) + " frequencies but " +
                                std::to_string(coherence.size()) + " coherence values");
  }
  if (!variance.empty() && variance.size() != n) {
    throw std::invalid_argument("FrequencyResponse: " + std::to_string(n) + " frequencies but " +
                                std::to_string(variance.size()) + " variances");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(f_hz[i] > 0.0) || (i > 0 && !(f_hz[i] > f_hz[i - 1]))) {
      throw std::invalid_argument("FrequencyResponse: frequencies must be positive and strictly increasing; point " +
                                  std::to_string(i) + " is " + std::to_string(f_hz[i]) + " Hz");
    }
  }
}

FrequencyResponse restrict_band(const FrequencyResponse& r, double f_min_hz, double f_max_hz) {
  FrequencyResponse out;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.f_hz[i] < f_min_hz || r.f_hz[i] > f_max_hz) continue;
    out.f_hz.push_back(r.f_hz[i]);
    out.h.push_back(r.h[i]);
    if (!r.coherence.empty()) out.coherence.push_back(r.coherence[i]);
    if (!r.variance.empty()) out.variance.push_back(r.variance[i]);
  }
  return out;
}

}  // namespace pneuma::analysis
