// Periodic multisine: x[n] = a Σ_k cos(2π b_k n / N + φ_k) over lines on DFT bins b_k of a
// period of N samples, so an integer number of periods has no leakage and the periods can be
// averaged (Pintelon & Schoukens 2012, ch. 5). The record is settle_periods + periods
// periods long; the settle periods let transients die and are discarded by the estimator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "pneuma/analysis/freqresp/excitation_summary.hpp"
#include "pneuma/analysis/freqresp/periodic.hpp"

namespace pneuma::analysis {

enum class MultisinePhases { schroeder, random };
enum class AmplitudeMeasure { peak, rms };

struct MultisineSpec {
  double f_min_hz = 0.0;
  double f_max_hz = 0.0;
  std::size_t lines = 0;            ///< requested; log-spaced lines that share a bin merge into one
  std::size_t period_samples = 0;   ///< N
  double amplitude = 1.0;           ///< peak or RMS of the sampled signal, per amplitude_measure
  AmplitudeMeasure amplitude_measure = AmplitudeMeasure::peak;
  MultisinePhases phases = MultisinePhases::schroeder;
  std::uint64_t seed = 1;           ///< random phases only
  std::size_t periods = 8;          ///< measured periods (≥ 2)
  std::size_t settle_periods = 1;   ///< periods played first and discarded
  /// Iterations of crest-factor reduction by clipping (see reduce_crest_factor) applied to the
  /// initial phases; 0 keeps the Schroeder or random phases as they are.
  std::size_t crest_iterations = 0;
};

class Multisine {
 public:
  /// Throws std::invalid_argument for a band outside (0, Nyquist), a band holding no bin of
  /// the period, fewer than 2 periods, or a non-positive amplitude.
  Multisine(const MultisineSpec& spec, double sample_period_s);

  /// Sample n of the record; 0 before n = 0 and after the record. O(1), no allocation.
  double value(std::int64_t n) const noexcept {
    if (n < 0 || n >= static_cast<std::int64_t>(total_samples_)) return 0.0;
    return period_[static_cast<std::size_t>(n) % period_.size()];
  }
  /// Writes samples first … first + out.size() − 1.
  void fill(std::span<double> out, std::int64_t first = 0) const noexcept;

  const MultisineSpec& spec() const { return spec_; }
  double sample_period_s() const { return sample_period_s_; }
  std::span<const std::size_t> bins() const { return bins_; }
  std::vector<double> line_f_hz() const;
  std::span<const double> phases_rad() const { return phases_rad_; }
  /// Amplitude a of each cosine.
  double line_amplitude() const { return line_amplitude_; }
  double peak() const { return peak_; }
  double rms() const { return rms_; }
  double crest_factor() const { return peak_ / rms_; }
  std::size_t total_samples() const { return total_samples_; }
  /// Where the estimator finds the periods and lines in a record that starts at n = 0.
  PeriodicLayout layout() const;
  ExcitationSummary summary() const;

 private:
  MultisineSpec spec_;
  double sample_period_s_;
  std::vector<std::size_t> bins_;
  std::vector<double> phases_rad_;
  std::vector<double> period_;
  double line_amplitude_ = 0.0;
  double peak_ = 0.0;
  double rms_ = 0.0;
  std::size_t total_samples_ = 0;
};

/// Bins b = round(f N T) of `lines` log-spaced frequencies in [f_min, f_max], kept inside the
/// band, increasing, duplicates removed. Throws as Multisine does.
std::vector<std::size_t> log_spaced_bins(double f_min_hz, double f_max_hz, std::size_t lines,
                                         std::size_t period_samples, double sample_period_s);

/// Schroeder's low-crest-factor phases for equal-power lines on arbitrary increasing bins:
/// φ_1 = 0, φ_k = −2π Σ_{l<k} (b_{l+1} − b_l) l / K (Schroeder, IEEE Trans. IT-16, 1970, with
/// the group delay of line l at the fraction l/K of the period); for consecutive bins this is
/// the classic φ_k = −π k(k−1)/K.
std::vector<double> schroeder_phases(std::span<const std::size_t> bins);

/// Phases of equal-amplitude lines on `bins` (period N) with a lower crest factor, from `phases`
/// by time/frequency swapping: clip one period's peaks, keep the phases of the clipped signal's
/// DFT at the lines, restore the amplitudes, repeat (Van der Ouderaa, Schoukens & Renneboog,
/// IEEE Trans. IM-37(1), 1988). Returns the best phases met. Schroeder's formula assumes dense
/// lines; on sparse log-spaced lines it does little better than random phases, and this helps.
std::vector<double> reduce_crest_factor(std::span<const std::size_t> bins, std::size_t period_samples,
                                        std::vector<double> phases, std::size_t iterations);

/// max|x| / rms(x) of one period of unit-amplitude cosines on `bins` with `phases`.
double multisine_crest_factor(std::span<const std::size_t> bins, std::size_t period_samples,
                              std::span<const double> phases);

}  // namespace pneuma::analysis
