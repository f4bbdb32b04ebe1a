// Figures of merit read off a frequency response on a grid, using only the points whose
// coherence reaches a threshold: gain and phase crossovers with the phase and gain margins of
// a loop gain L, and the −3 dB bandwidth and resonance peak of a closed-loop response.
// Between grid points, log|H| and the unwrapped phase are interpolated linearly in log f.
// A quantity that does not exist in the band is an empty optional with a note saying why.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "pneuma/analysis/freqresp/frequency_response.hpp"

namespace pneuma::analysis {

struct MarginOptions {
  double coherence_min = 0.9;
  double first_phase_max_deg = 90.0;  ///< see UnwrapOptions
};

struct GainCrossover {  ///< |L| = 1
  double f_hz;
  double omega_rad_s;
  double phase_deg;         ///< unwrapped ∠L there
  double phase_margin_deg;  ///< 180° + ∠L, reduced to (−180°, 180°]
};

struct PhaseCrossover {  ///< ∠L = −180° (mod 360°)
  double f_hz;
  double omega_rad_s;
  double phase_deg;       ///< the level crossed: −180°, −540°, …
  double gain;            ///< |L| there
  double gain_margin_db;  ///< −20 log10 |L|
};

struct Margins {
  std::vector<GainCrossover> gain_crossovers;
  std::vector<PhaseCrossover> phase_crossovers;
  std::optional<GainCrossover> phase_margin;   ///< the crossover with the smallest phase margin
  std::optional<PhaseCrossover> gain_margin;   ///< the phase crossover with the smallest |margin| in dB
  std::string phase_margin_note;               ///< why phase_margin is empty
  std::string gain_margin_note;                ///< why gain_margin is empty
  double band_min_hz = 0.0;                    ///< lowest and highest point used
  double band_max_hz = 0.0;
  std::size_t points_used = 0;
};

/// Throws std::invalid_argument when fewer than 2 points reach the coherence threshold.
Margins loop_margins(const FrequencyResponse& loop_gain, const MarginOptions& options = {});

struct Bandwidth {
  std::optional<double> f_hz;        ///< first frequency where |T| falls 3.01 dB (1/√2) below the reference
  double reference_gain = 0.0;       ///< |T| at the lowest reliable frequency
  double reference_f_hz = 0.0;
  std::string note;                  ///< why f_hz is empty
  std::optional<double> omega_rad_s() const;
};

Bandwidth bandwidth_3db(const FrequencyResponse& closed_loop, double coherence_min = 0.9);

struct ResonancePeak {
  std::optional<double> f_hz;   ///< interior maximum of |H|, refined by a parabola in (log f, dB)
  double gain = 0.0;            ///< |H| at the peak
  double gain_db = 0.0;
  double relative_db = 0.0;     ///< peak over the lowest reliable frequency's gain
  std::string note;             ///< why f_hz is empty (maximum at a band edge)
};

ResonancePeak resonance_peak(const FrequencyResponse& response, double coherence_min = 0.9);

}  // namespace pneuma::analysis
