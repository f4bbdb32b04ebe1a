#include "pneuma/analysis/freqresp/margins.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "excitation_checks.hpp"
#include "pneuma/analysis/freqresp/phase.hpp"

namespace pneuma::analysis {

namespace {

using detail::format_number;

// The reliable points as (ln f, ln|H|, unwrapped phase in degrees): the interpolation variables.
struct Reliable {
  std::vector<double> log_f;
  std::vector<double> log_gain;
  std::vector<double> phase_deg;
  double f(std::size_t i) const { return std::exp(log_f[i]); }
  std::size_t size() const { return log_f.size(); }
};

Reliable reliable(const FrequencyResponse& r, double coherence_min, double first_phase_max_deg, const char* who) {
  r.validate();
  const std::vector<std::size_t> idx = reliable_points(r, coherence_min);
  if (idx.size() < 2) {
    throw std::invalid_argument(std::string(who) + ": only " + std::to_string(idx.size()) + " of " +
                                std::to_string(r.size()) + " points have coherence ≥ " + format_number(coherence_min) +
                                "; measure longer or with a larger amplitude, or lower the threshold");
  }
  const std::vector<double> phase = unwrap_phase_deg(r, {coherence_min, first_phase_max_deg});
  Reliable out;
  for (std::size_t i : idx) {
    out.log_f.push_back(std::log(r.f_hz[i]));
    out.log_gain.push_back(std::log(std::abs(r.h[i])));
    out.phase_deg.push_back(phase[i]);
  }
  return out;
}

double lerp(double a, double b, double t) { return a + t * (b - a); }

double to_db(double log_gain) { return 20.0 * log_gain / std::numbers::ln10; }

std::string band_text(const Reliable& p) {
  return "[" + format_number(p.f(0)) + ", " + format_number(p.f(p.size() - 1)) + "] Hz";
}

}  // namespace

Margins loop_margins(const FrequencyResponse& loop_gain, const MarginOptions& options) {
  const Reliable p = reliable(loop_gain, options.coherence_min, options.first_phase_max_deg, "loop margins");
  Margins m;
  m.points_used = p.size();
  m.band_min_hz = p.f(0);
  m.band_max_hz = p.f(p.size() - 1);

  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double g0 = p.log_gain[i];
    const double g1 = p.log_gain[i + 1];
    if ((g0 >= 0.0) != (g1 >= 0.0)) {
      const double t = g0 / (g0 - g1);
      GainCrossover c{};
      c.f_hz = std::exp(lerp(p.log_f[i], p.log_f[i + 1], t));
      c.omega_rad_s = omega_rad_s(c.f_hz);
      c.phase_deg = lerp(p.phase_deg[i], p.phase_deg[i + 1], t);
      c.phase_margin_deg = std::remainder(180.0 + c.phase_deg, 360.0);
      m.gain_crossovers.push_back(c);
    }
    // Levels −180° + 360° k inside [φ_i, φ_{i+1}]; a level met exactly at a point counts once.
    const double p0 = p.phase_deg[i];
    const double p1 = p.phase_deg[i + 1];
    const double lo = std::min(p0, p1);
    const double hi = std::max(p0, p1);
    for (double k = std::ceil((lo + 180.0) / 360.0); -180.0 + 360.0 * k <= hi; k += 1.0) {
      const double level = -180.0 + 360.0 * k;
      if (level == p0 && i > 0) continue;
      if (p1 == p0) continue;
      const double t = (level - p0) / (p1 - p0);
      PhaseCrossover c{};
      c.f_hz = std::exp(lerp(p.log_f[i], p.log_f[i + 1], t));
      c.omega_rad_s = omega_rad_s(c.f_hz);
      c.phase_deg = level;
      const double log_gain = lerp(g0, g1, t);
      c.gain = std::exp(log_gain);
      c.gain_margin_db = -to_db(log_gain);
      m.phase_crossovers.push_back(c);
    }
  }

  if (!m.gain_crossovers.empty()) {
    m.phase_margin = *std::min_element(m.gain_crossovers.begin(), m.gain_crossovers.end(),
                                       [](const auto& a, const auto& b) { return a.phase_margin_deg < b.phase_margin_deg; });
  } else {
    const auto [lo, hi] = std::minmax_element(p.log_gain.begin(), p.log_gain.end());
    const bool above = *lo > 0.0;
    m.phase_margin_note = "no gain crossover (|L| = 1) in the reliable band " + band_text(p) + ": |L| stays " +
                          (above ? "above" : "below") + " 1 (from " + format_number(to_db(*lo)) + " to " +
                          format_number(to_db(*hi)) + " dB), so the crossover lies " +
                          (above ? "above" : "below") + " the band; widen the band";
  }
  if (!m.phase_crossovers.empty()) {
    m.gain_margin = *std::min_element(m.phase_crossovers.begin(), m.phase_crossovers.end(), [](const auto& a, const auto& b) {
      return std::abs(a.gain_margin_db) < std::abs(b.gain_margin_db);
    });
  } else {
    const auto [lo, hi] = std::minmax_element(p.phase_deg.begin(), p.phase_deg.end());
    m.gain_margin_note = "no phase crossover (phase = −180° mod 360°) in the reliable band " + band_text(p) +
                         ": the unwrapped phase stays between " + format_number(*lo) + "° and " + format_number(*hi) +
                         "°, so the gain margin is not bounded by a measurement in the band";
  }
  return m;
}

std::optional<double> Bandwidth::omega_rad_s() const {
  if (!f_hz) return std::nullopt;
  return analysis::omega_rad_s(*f_hz);
}

Bandwidth bandwidth_3db(const FrequencyResponse& closed_loop, double coherence_min) {
  const Reliable p = reliable(closed_loop, coherence_min, 90.0, "bandwidth");
  Bandwidth b;
  b.reference_f_hz = p.f(0);
  b.reference_gain = std::exp(p.log_gain[0]);
  // −3.01 dB: |T| = |T(f_low)|/√2, half power.
  const double target = p.log_gain[0] - 0.5 * std::log(2.0);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    if (p.log_gain[i] >= target && p.log_gain[i + 1] < target) {
      const double t = (p.log_gain[i] - target) / (p.log_gain[i] - p.log_gain[i + 1]);
      b.f_hz = std::exp(lerp(p.log_f[i], p.log_f[i + 1], t));
      return b;
    }
  }
  b.note = "no −3 dB point in the reliable band " + band_text(p) + ": |T| stays within 3.01 dB below its gain " +
           format_number(b.reference_gain) + " at " + format_number(b.reference_f_hz) +
           " Hz, so the bandwidth lies above the band";
  return b;
}

ResonancePeak resonance_peak(const FrequencyResponse& response, double coherence_min) {
  const Reliable p = reliable(response, coherence_min, 90.0, "resonance peak");
  ResonancePeak r;
  const auto it = std::max_element(p.log_gain.begin(), p.log_gain.end());
  const auto i = static_cast<std::size_t>(it - p.log_gain.begin());
  r.gain = std::exp(*it);
  if (i == 0 || i + 1 == p.size()) {
    r.gain_db = to_db(*it);
    r.relative_db = r.gain_db - to_db(p.log_gain[0]);
    r.note = std::string("no interior peak in the reliable band ") + band_text(p) + ": the largest gain is at the " +
             (i == 0 ? "lowest" : "highest") + " frequency";
    return r;
  }
  // Vertex of the parabola through the three points in (ln f, ln|H|).
  const double x0 = p.log_f[i - 1], x1 = p.log_f[i], x2 = p.log_f[i + 1];
  const double y0 = p.log_gain[i - 1], y1 = p.log_gain[i], y2 = p.log_gain[i + 1];
  const double d01 = (y1 - y0) / (x1 - x0);
  const double d12 = (y2 - y1) / (x2 - x1);
  const double a = (d12 - d01) / (x2 - x0);
  double x = x1;
  double y = y1;
  if (a < 0.0) {
    const double bcoef = d01 - a * (x0 + x1);
    x = std::clamp(-bcoef / (2.0 * a), x0, x2);
    y = y0 + d01 * (x - x0) + a * (x - x0) * (x - x1);
  }
  r.f_hz = std::exp(x);
  r.gain = std::exp(y);
  r.gain_db = to_db(y);
  r.relative_db = r.gain_db - to_db(p.log_gain[0]);
  return r;
}

}  // namespace pneuma::analysis
