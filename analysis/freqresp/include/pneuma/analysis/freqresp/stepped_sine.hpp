// Stepped sines: one frequency at a time, held for a settle time and then for a whole number of
// cycles over which the response is measured by single-bin DFT (sine_correlation.hpp). Each
// frequency is snapped so that `cycles` cycles fill an integer number M of samples, which makes
// the correlation exact for a sinusoid (no leakage from the mean or from other frequencies).
// The phase runs on continuously from one step into the next.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "pneuma/analysis/freqresp/excitation_summary.hpp"

namespace pneuma::analysis {

struct SteppedSineSpec {
  std::vector<double> f_hz;    ///< in (0, Nyquist), any order
  double amplitude = 1.0;      ///< peak of each sine
  double settle_s = 1.0;       ///< held before measuring, at every step
  std::size_t cycles = 10;     ///< measured cycles per step
};

struct SineStep {
  double f_hz;                  ///< snapped frequency cycles / (M T)
  std::int64_t start;           ///< first sample of the step
  std::int64_t measure_start;   ///< first measured sample (after the settle)
  std::size_t measure_samples;  ///< M
  double phase_rad;             ///< phase at the step's first sample
};

class SteppedSine {
 public:
  /// Throws std::invalid_argument for an empty list, a frequency outside (0, Nyquist), zero
  /// cycles or a negative settle time.
  SteppedSine(const SteppedSineSpec& spec, double sample_period_s);

  /// Sample n; 0 outside the record. O(log steps), no allocation.
  double value(std::int64_t n) const noexcept;
  void fill(std::span<double> out, std::int64_t first = 0) const noexcept;

  const SteppedSineSpec& spec() const { return spec_; }
  double sample_period_s() const { return sample_period_s_; }
  std::span<const SineStep> steps() const { return steps_; }
  std::size_t total_samples() const { return static_cast<std::size_t>(end_); }
  ExcitationSummary summary() const;

 private:
  SteppedSineSpec spec_;
  double sample_period_s_;
  std::vector<SineStep> steps_;
  std::vector<std::int64_t> starts_;
  std::int64_t end_ = 0;
};

}  // namespace pneuma::analysis
