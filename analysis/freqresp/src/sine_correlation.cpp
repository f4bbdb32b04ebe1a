#include "pneuma/analysis/freqresp/sine_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

namespace pneuma::analysis {

std::complex<double> sine_coefficient(std::span<const double> x, double f_hz, double sample_period_s) {
  const double cycles_per_sample = f_hz * sample_period_s;
  std::complex<double> acc = 0.0;
  for (std::size_t m = 0; m < x.size(); ++m) {
    const double turns = std::fmod(cycles_per_sample * static_cast<double>(m), 1.0);
    acc += x[m] * std::polar(1.0, -2.0 * std::numbers::pi * turns);
  }
  return 2.0 * acc / static_cast<double>(x.size());
}

SineFit fit_sine(std::span<const double> x, double f_hz, double sample_period_s) {
  SineFit s{};
  s.c = sine_coefficient(x, f_hz, sample_period_s);
  const double n = static_cast<double>(x.size());
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  var /= n;
  const double sine_power = 0.5 * std::norm(s.c);
  s.fraction = var > 0.0 ? std::min(1.0, sine_power / var) : 0.0;
  s.residual_variance = std::max(0.0, var - sine_power);
  return s;
}

namespace {

void check_record(const SteppedSine& excitation, std::size_t samples, const char* name) {
  if (samples < excitation.total_samples()) {
    throw std::invalid_argument("stepped-sine estimate: signal " + std::string(name) + " has " +
                                std::to_string(samples) + " samples; the stepped-sine record needs " +
                                std::to_string(excitation.total_samples()));
  }
}

SineFit fit_step(std::span<const double> x, const SineStep& step, double sample_period_s) {
  return fit_sine(x.subspan(static_cast<std::size_t>(step.measure_start), step.measure_samples), step.f_hz,
                  sample_period_s);
}

}  // namespace

SteppedEstimate stepped_sine_response(const SteppedSine& excitation, std::span<const double> u,
                                      std::span<const double> y) {
  check_record(excitation, u.size(), "u");
  check_record(excitation, y.size(), "y");
  const double t = excitation.sample_period_s();
  std::vector<std::size_t> order(excitation.steps().size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return excitation.steps()[a].f_hz < excitation.steps()[b].f_hz; });
  SteppedEstimate e;
  for (std::size_t i : order) {
    const SineStep& step = excitation.steps()[i];
    if (!e.response.f_hz.empty() && step.f_hz <= e.response.f_hz.back()) continue;
    const SineFit fu = fit_step(u, step, t);
    const SineFit fy = fit_step(y, step, t);
    const std::complex<double> h = fy.c / fu.c;
    const double m = static_cast<double>(step.measure_samples);
    // Var of (2/M) Σ r[n] e^{−jθn} for white r of variance σ² is 4σ²/M.
    const double rel = 4.0 * fy.residual_variance / (m * std::norm(fy.c)) +
                       4.0 * fu.residual_variance / (m * std::norm(fu.c));
    e.response.f_hz.push_back(step.f_hz);
    e.response.h.push_back(h);
    e.response.coherence.push_back(fu.fraction * fy.fraction);
    e.response.variance.push_back(std::norm(h) * rel);
    e.u_coefficient.push_back(fu.c);
    e.y_coefficient.push_back(fy.c);
  }
  return e;
}

}  // namespace pneuma::analysis
