#include "pneuma/analysis/freqresp/log_chirp.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "excitation_checks.hpp"
#include "pneuma/analysis/freqresp/fft.hpp"

namespace pneuma::analysis {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;
}

LogChirp::LogChirp(const LogChirpSpec& spec, double sample_period_s) : spec_(spec), sample_period_s_(sample_period_s) {
  detail::check_sample_period(sample_period_s, "log chirp");
  detail::check_band(spec.f_min_hz, spec.f_max_hz, sample_period_s, "log chirp");
  if (spec.repeats == 0) throw std::invalid_argument("log chirp: the record needs at least 1 block (repeats ≥ 1)");
  if (spec.settle_blocks >= spec.repeats) {
    throw std::invalid_argument("log chirp: " + std::to_string(spec.settle_blocks) + " settle block(s) leave none of " +
                                std::to_string(spec.repeats) + " to measure");
  }
  if (!(spec.amplitude > 0.0) || !(spec.rest_s >= 0.0)) {
    throw std::invalid_argument("log chirp: the amplitude must be positive and the rest non-negative");
  }
  // The phase at t = D is 2π D (f_max − f_min)/ln(f_max/f_min); a whole number of cycles there
  // makes the sweep end at sin = 0.
  const double log_ratio = std::log(spec.f_max_hz / spec.f_min_hz);
  const double cycles = std::round(spec.duration_s * (spec.f_max_hz - spec.f_min_hz) / log_ratio);
  if (!(cycles >= 2.0)) {
    throw std::invalid_argument("log chirp: a sweep of " + detail::format_number(spec.duration_s) + " s over [" +
                                detail::format_number(spec.f_min_hz) + ", " + detail::format_number(spec.f_max_hz) +
                                "] Hz holds fewer than 2 cycles; lengthen it");
  }
  duration_s_ = cycles * log_ratio / (spec.f_max_hz - spec.f_min_hz);
  rate_s_ = duration_s_ / log_ratio;
  sweep_samples_ = static_cast<std::size_t>(std::ceil(duration_s_ / sample_period_s - 1e-9));
  // The rest is lengthened by the few samples that make the block a fast DFT length.
  block_samples_ = fast_dft_length(sweep_samples_ + static_cast<std::size_t>(std::llround(spec.rest_s / sample_period_s)));
}

double LogChirp::value(std::int64_t n) const noexcept {
  if (n < 0 || n >= static_cast<std::int64_t>(total_samples())) return 0.0;
  const std::size_t m = static_cast<std::size_t>(n) % block_samples_;
  if (m >= sweep_samples_) return 0.0;
  const double t = static_cast<double>(m) * sample_period_s_;
  return spec_.amplitude * std::sin(two_pi * spec_.f_min_hz * rate_s_ * std::expm1(t / rate_s_));
}

void LogChirp::fill(std::span<double> out, std::int64_t first) const noexcept {
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = value(first + static_cast<std::int64_t>(i));
}

double LogChirp::frequency_hz(double t_s) const { return spec_.f_min_hz * std::exp(t_s / rate_s_); }

PeriodicLayout LogChirp::layout() const {
  PeriodicLayout l;
  l.period_samples = block_samples_;
  l.settle_periods = spec_.settle_blocks;
  l.periods = spec_.repeats - spec_.settle_blocks;
  const double record_s = static_cast<double>(block_samples_) * sample_period_s_;
  const auto lo = static_cast<std::size_t>(std::ceil(spec_.f_min_hz * record_s));
  const auto hi = static_cast<std::size_t>(std::floor(spec_.f_max_hz * record_s));
  for (std::size_t b = std::max<std::size_t>(lo, 1); b <= hi && b <= (block_samples_ - 1) / 2; ++b) l.bins.push_back(b);
  return l;
}

ExcitationSummary LogChirp::summary() const {
  ExcitationSummary s;
  s.kind = "log_chirp";
  s.f_min_hz = spec_.f_min_hz;
  s.f_max_hz = spec_.f_max_hz;
  s.amplitude = spec_.amplitude;
  s.amplitude_definition = "peak of the sine";
  s.sample_period_s = sample_period_s_;
  s.duration_s = static_cast<double>(total_samples()) * sample_period_s_;
  s.details = "sweep " + detail::format_number(duration_s_) + " s then " +
              detail::format_number(static_cast<double>(block_samples_ - sweep_samples_) * sample_period_s_) +
              " s rest, " + std::to_string(spec_.repeats) + " block(s), " + std::to_string(spec_.settle_blocks) +
              " discarded";
  return s;
}

}  // namespace pneuma::analysis
