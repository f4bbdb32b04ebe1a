// Exponential (log) swept sine x(t) = A sin(2π f_min L (e^{t/L} − 1)), L = D / ln(f_max/f_min),
// whose instantaneous frequency f_min e^{t/L} runs from f_min to f_max in D seconds (Farina,
// AES 108th conv., 2000). D is snapped so the sweep holds a whole number of cycles and ends at
// zero. Each block is the sweep followed by rest_s of silence (lengthened by a few samples to a
// fast DFT length); the blocks repeat, so the record is also a periodic signal of period
// block_samples and the periodic estimator applies. A rest at least as long as the plant's decay
// makes even the first block usable (it starts and ends at rest: its DFT ratio is exact).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "pneuma/analysis/freqresp/excitation_summary.hpp"
#include "pneuma/analysis/freqresp/periodic.hpp"

namespace pneuma::analysis {

struct LogChirpSpec {
  double f_min_hz = 0.0;
  double f_max_hz = 0.0;
  double duration_s = 0.0;        ///< sweep time D (snapped to whole cycles)
  double amplitude = 1.0;         ///< peak A of the sine
  double rest_s = 0.0;            ///< silence after each sweep
  std::size_t repeats = 1;        ///< blocks in the record (settle included)
  std::size_t settle_blocks = 0;  ///< blocks the periodic estimator discards
};

class LogChirp {
 public:
  /// Throws std::invalid_argument for a band outside (0, Nyquist), a sweep shorter than a few
  /// cycles, or a zero repeat count.
  LogChirp(const LogChirpSpec& spec, double sample_period_s);

  /// Sample n; 0 outside the record and during the rests. O(1), no allocation.
  double value(std::int64_t n) const noexcept;
  void fill(std::span<double> out, std::int64_t first = 0) const noexcept;

  const LogChirpSpec& spec() const { return spec_; }
  double duration_s() const { return duration_s_; }
  /// Instantaneous frequency at time t into a sweep.
  double frequency_hz(double t_s) const;
  std::size_t sweep_samples() const { return sweep_samples_; }
  std::size_t block_samples() const { return block_samples_; }
  std::size_t total_samples() const { return block_samples_ * spec_.repeats; }
  /// The blocks as periods, with every bin of the block inside [f_min, f_max].
  PeriodicLayout layout() const;
  ExcitationSummary summary() const;

 private:
  LogChirpSpec spec_;
  double sample_period_s_;
  double duration_s_;
  double rate_s_;  ///< L
  std::size_t sweep_samples_;
  std::size_t block_samples_;
};

}  // namespace pneuma::analysis
