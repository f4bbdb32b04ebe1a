#include "pneuma/analysis/freqresp/stepped_sine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "excitation_checks.hpp"

namespace pneuma::analysis {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;
}

SteppedSine::SteppedSine(const SteppedSineSpec& spec, double sample_period_s)
    : spec_(spec), sample_period_s_(sample_period_s) {
  detail::check_sample_period(sample_period_s, "stepped sine");
  if (spec.f_hz.empty()) throw std::invalid_argument("stepped sine: give at least one frequency");
  if (spec.cycles == 0) throw std::invalid_argument("stepped sine: measure at least 1 cycle per step");
  if (!(spec.settle_s >= 0.0)) {
    throw std::invalid_argument("stepped sine: the settle time must be non-negative, got " +
                                detail::format_number(spec.settle_s) + " s");
  }
  if (!(spec.amplitude > 0.0)) throw std::invalid_argument("stepped sine: the amplitude must be positive");
  const auto cycles = static_cast<std::int64_t>(spec.cycles);
  const auto settle = static_cast<std::int64_t>(std::ceil(spec.settle_s / sample_period_s - 1e-9));
  std::int64_t start = 0;
  double phase = 0.0;
  for (double f : spec.f_hz) {
    detail::check_frequency(f, sample_period_s, "stepped sine");
    // M samples hold exactly `cycles` cycles; more than 2 samples per cycle keeps f below Nyquist.
    auto m = std::max<std::int64_t>(std::llround(static_cast<double>(cycles) / (f * sample_period_s)), 2 * cycles + 1);
    SineStep step{};
    step.f_hz = static_cast<double>(cycles) / (static_cast<double>(m) * sample_period_s);
    step.start = start;
    step.measure_start = start + settle;
    step.measure_samples = static_cast<std::size_t>(m);
    step.phase_rad = phase;
    steps_.push_back(step);
    starts_.push_back(start);
    const std::int64_t length = settle + m;
    phase = std::remainder(phase + two_pi * step.f_hz * static_cast<double>(length) * sample_period_s, two_pi);
    start += length;
  }
  end_ = start;
}

double SteppedSine::value(std::int64_t n) const noexcept {
  if (n < 0 || n >= end_) return 0.0;
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), n);
  const SineStep& step = steps_[static_cast<std::size_t>(it - starts_.begin()) - 1];
  const auto m = static_cast<std::int64_t>(step.measure_samples);
  // (k · cycles) mod M in integers: the angle 2π f k T stays exact over long steps.
  const std::int64_t k = n - step.start;
  const auto turns = (k * static_cast<std::int64_t>(spec_.cycles)) % m;
  return spec_.amplitude * std::sin(step.phase_rad + two_pi * static_cast<double>(turns) / static_cast<double>(m));
}

void SteppedSine::fill(std::span<double> out, std::int64_t first) const noexcept {
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = value(first + static_cast<std::int64_t>(i));
}

ExcitationSummary SteppedSine::summary() const {
  ExcitationSummary s;
  s.kind = "stepped_sine";
  s.f_min_hz = steps_.front().f_hz;
  s.f_max_hz = steps_.front().f_hz;
  for (const SineStep& st : steps_) {
    s.f_min_hz = std::min(s.f_min_hz, st.f_hz);
    s.f_max_hz = std::max(s.f_max_hz, st.f_hz);
  }
  s.amplitude = spec_.amplitude;
  s.amplitude_definition = "peak of each sine";
  s.lines = steps_.size();
  s.sample_period_s = sample_period_s_;
  s.duration_s = static_cast<double>(end_) * sample_period_s_;
  s.details = std::to_string(steps_.size()) + " steps, settle " + detail::format_number(spec_.settle_s) + " s, " +
              std::to_string(spec_.cycles) + " cycles measured per step";
  return s;
}

}  // namespace pneuma::analysis
