// Test support: play an excitation through a simulated plant and estimate its response.
#pragma once

#include <cmath>
#include <vector>

#include "pneuma/analysis/freqresp/estimate.hpp"
#include "pneuma/analysis/freqresp/excitation.hpp"

namespace freqresp_test {

namespace fr = pneuma::analysis;

/// n frequencies log-spaced over [f0, f1].
inline std::vector<double> log_frequencies(double f0_hz, double f1_hz, std::size_t n) {
  std::vector<double> f(n);
  for (std::size_t i = 0; i < n; ++i) f[i] = f0_hz * std::pow(f1_hz / f0_hz, double(i) / double(n - 1));
  return f;
}

template <class Generator>
std::vector<double> samples(const Generator& g) {
  std::vector<double> u(g.total_samples());
  g.fill(u);
  return u;
}

template <class Plant>
fr::PeriodicEstimate run_multisine(Plant&& plant, const fr::MultisineSpec& spec, double t_s) {
  const fr::Multisine g(spec, t_s);
  const std::vector<double> u = samples(g);
  const std::vector<double> y = plant(u);
  return fr::periodic_response(u, y, g.layout(), t_s);
}

/// A repeated chirp with rests, estimated as a periodic signal of period = one block.
template <class Plant>
fr::PeriodicEstimate run_chirp_blocks(Plant&& plant, const fr::LogChirpSpec& spec, double t_s) {
  const fr::LogChirp g(spec, t_s);
  const std::vector<double> u = samples(g);
  const std::vector<double> y = plant(u);
  return fr::periodic_response(u, y, g.layout(), t_s);
}

/// The chirp record estimated by Welch H1, as for any non-periodic excitation.
template <class Plant>
fr::H1Estimate run_chirp_welch(Plant&& plant, const fr::LogChirpSpec& spec, double t_s, std::size_t segment) {
  const fr::LogChirp g(spec, t_s);
  const std::vector<double> u = samples(g);
  const std::vector<double> y = plant(u);
  return fr::h1_welch(u, y, t_s, segment, 0.5, fr::Window::hann);
}

template <class Plant>
fr::SteppedEstimate run_stepped(Plant&& plant, const fr::SteppedSineSpec& spec, double t_s) {
  const fr::SteppedSine g(spec, t_s);
  const std::vector<double> u = samples(g);
  const std::vector<double> y = plant(u);
  return fr::stepped_sine_response(g, u, y);
}

}  // namespace freqresp_test
