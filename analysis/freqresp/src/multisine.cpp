#include "pneuma/analysis/freqresp/multisine.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "excitation_checks.hpp"
#include "pneuma/analysis/freqresp/fft.hpp"

namespace pneuma::analysis {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// Uniform in [0, 2π) from the raw 64-bit output, which the standard fixes for mt19937_64, so a
// seed gives the same phases with any standard library (std::uniform_real_distribution does not).
std::vector<double> random_phases(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> phases(count);
  for (double& p : phases) p = two_pi * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return phases;
}

// One period of Σ_k cos(2π b_k n/N + φ_k): X[b_k] = (N/2) e^{jφ_k} and the inverse DFT.
void synthesize(RealDft& dft, std::span<const std::size_t> bins, std::span<const double> phases,
                std::span<double> period) {
  std::vector<std::complex<double>> spectrum(dft.bins(), 0.0);
  for (std::size_t k = 0; k < bins.size(); ++k) {
    spectrum[bins[k]] = std::polar(static_cast<double>(dft.size()) / 2.0, phases[k]);
  }
  dft.inverse(spectrum, period);
}

double crest_factor_of(std::span<const double> x) {
  double peak = 0.0;
  double power = 0.0;
  for (double v : x) {
    peak = std::max(peak, std::abs(v));
    power += v * v;
  }
  return peak / std::sqrt(power / static_cast<double>(x.size()));
}

}  // namespace

double multisine_crest_factor(std::span<const std::size_t> bins, std::size_t period_samples,
                              std::span<const double> phases) {
  RealDft dft(period_samples);
  std::vector<double> x(period_samples);
  synthesize(dft, bins, phases, x);
  return crest_factor_of(x);
}

std::vector<double> reduce_crest_factor(std::span<const std::size_t> bins, std::size_t period_samples,
                                        std::vector<double> phases, std::size_t iterations) {
  RealDft dft(period_samples);
  std::vector<double> x(period_samples);
  std::vector<std::complex<double>> spectrum(dft.bins());
  std::vector<double> best = phases;
  double best_crest = std::numeric_limits<double>::infinity();
  const double rms = std::sqrt(static_cast<double>(bins.size()) / 2.0);
  for (std::size_t it = 0; it <= iterations; ++it) {
    synthesize(dft, bins, phases, x);
    const double crest = crest_factor_of(x);
    if (crest < best_crest) {
      best_crest = crest;
      best = phases;
    }
    if (it == iterations) break;
    // Clipping halfway between the RMS and the peak converged fastest of the levels tried
    // (0.3 … 0.85 of the way) on log-spaced lines.
    const double level = rms + 0.5 * (crest * rms - rms);
    for (double& v : x) v = std::clamp(v, -level, level);
    dft.transform(x, spectrum);
    for (std::size_t k = 0; k < bins.size(); ++k) phases[k] = std::arg(spectrum[bins[k]]);
  }
  return best;
}

std::vector<std::size_t> log_spaced_bins(double f_min_hz, double f_max_hz, std::size_t lines,
                                         std::size_t period_samples, double sample_period_s) {
  detail::check_sample_period(sample_period_s, "multisine");
  detail::check_band(f_min_hz, f_max_hz, sample_period_s, "multisine");
  if (lines == 0) throw std::invalid_argument("multisine: ask for at least 1 line");
  if (period_samples < 4) {
    throw std::invalid_argument("multisine: a period of " + std::to_string(period_samples) +
                                " samples is too short; use at least 4");
  }
  const double record_s = static_cast<double>(period_samples) * sample_period_s;
  const double resolution_hz = 1.0 / record_s;
  // Bins inside the band; the small tolerance keeps a band edge that falls on a bin.
  const double lo = std::ceil(f_min_hz * record_s - 1e-9);
  const double hi = std::min(std::floor(f_max_hz * record_s + 1e-9), static_cast<double>((period_samples - 1) / 2));
  if (lo < 1.0 || lo > hi) {
    throw std::invalid_argument("multisine: the band [" + detail::format_number(f_min_hz) + ", " +
                                detail::format_number(f_max_hz) + "] Hz holds no DFT bin of a period of " +
                                std::to_string(period_samples) + " samples (bins every " +
                                detail::format_number(resolution_hz) +
                                " Hz); lengthen the period or widen the band");
  }
  std::vector<std::size_t> bins;
  bins.reserve(lines);
  for (std::size_t i = 0; i < lines; ++i) {
    const double frac = lines == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(lines - 1);
    const double f = f_min_hz * std::pow(f_max_hz / f_min_hz, frac);
    const double b = std::clamp(std::round(f * record_s), lo, hi);
    bins.push_back(static_cast<std::size_t>(b));
  }
  bins.erase(std::unique(bins.begin(), bins.end()), bins.end());
  return bins;
}

std::vector<double> schroeder_phases(std::span<const std::size_t> bins) {
  const std::size_t count = bins.size();
  std::vector<double> phases(count, 0.0);
  for (std::size_t k = 1; k < count; ++k) {
    const double step = static_cast<double>(bins[k] - bins[k - 1]);
    phases[k] = std::remainder(phases[k - 1] - two_pi * step * static_cast<double>(k) / static_cast<double>(count),
                               two_pi);
  }
  return phases;
}

Multisine::Multisine(const MultisineSpec& spec, double sample_period_s)
    : spec_(spec), sample_period_s_(sample_period_s) {
  bins_ = log_spaced_bins(spec.f_min_hz, spec.f_max_hz, spec.lines, spec.period_samples, sample_period_s);
  if (spec.periods < 2) {
    throw std::invalid_argument("multisine: " + std::to_string(spec.periods) +
                                " measured period(s) is too few; the period-to-period variance and the "
                                "coherence need at least 2");
  }
  if (!(spec.amplitude > 0.0) || !std::isfinite(spec.amplitude)) {
    throw std::invalid_argument("multisine: the amplitude must be positive and finite, got " +
                                detail::format_number(spec.amplitude));
  }
  phases_rad_ = spec.phases == MultisinePhases::schroeder ? schroeder_phases(bins_)
                                                          : random_phases(bins_.size(), spec.seed);
  if (spec.crest_iterations > 0) {
    phases_rad_ = reduce_crest_factor(bins_, spec.period_samples, std::move(phases_rad_), spec.crest_iterations);
  }
  const std::size_t n_period = spec.period_samples;
  period_.assign(n_period, 0.0);
  RealDft dft(n_period);
  synthesize(dft, bins_, phases_rad_, period_);
  double peak = 0.0;
  double power = 0.0;
  for (double x : period_) {
    peak = std::max(peak, std::abs(x));
    power += x * x;
  }
  const double rms = std::sqrt(power / static_cast<double>(n_period));
  line_amplitude_ = spec.amplitude / (spec.amplitude_measure == AmplitudeMeasure::peak ? peak : rms);
  for (double& x : period_) x *= line_amplitude_;
  peak_ = peak * line_amplitude_;
  rms_ = rms * line_amplitude_;
  total_samples_ = (spec.settle_periods + spec.periods) * n_period;
}

void Multisine::fill(std::span<double> out, std::int64_t first) const noexcept {
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = value(first + static_cast<std::int64_t>(i));
}

std::vector<double> Multisine::line_f_hz() const {
  std::vector<double> f;
  f.reserve(bins_.size());
  const double record_s = static_cast<double>(spec_.period_samples) * sample_period_s_;
  for (std::size_t b : bins_) f.push_back(static_cast<double>(b) / record_s);
  return f;
}

PeriodicLayout Multisine::layout() const {
  PeriodicLayout l;
  l.period_samples = spec_.period_samples;
  l.settle_periods = spec_.settle_periods;
  l.periods = spec_.periods;
  l.bins = bins_;
  return l;
}

ExcitationSummary Multisine::summary() const {
  ExcitationSummary s;
  s.kind = "multisine";
  const std::vector<double> f = line_f_hz();
  s.f_min_hz = f.front();
  s.f_max_hz = f.back();
  s.amplitude = spec_.amplitude_measure == AmplitudeMeasure::peak ? peak_ : rms_;
  s.amplitude_definition = spec_.amplitude_measure == AmplitudeMeasure::peak ? "peak of the sampled signal"
                                                                             : "RMS of the sampled signal";
  s.lines = bins_.size();
  s.sample_period_s = sample_period_s_;
  s.duration_s = static_cast<double>(total_samples_) * sample_period_s_;
  s.details = std::string(spec_.phases == MultisinePhases::schroeder ? "Schroeder phases" : "random phases, seed " +
                                                                          std::to_string(spec_.seed)) +
              "; period " + std::to_string(spec_.period_samples) + " samples; " + std::to_string(spec_.periods) +
              " periods measured after " + std::to_string(spec_.settle_periods) + " settle period(s); " +
              std::to_string(spec_.crest_iterations) + " crest-factor iterations; line amplitude " +
              detail::format_number(line_amplitude_) + "; crest factor " + detail::format_number(crest_factor());
  return s;
}

}  // namespace pneuma::analysis
