#include "pneuma/analysis/freqresp/welch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "pneuma/analysis/freqresp/fft.hpp"

namespace pneuma::analysis {

namespace {

std::size_t segment_step(const WelchOptions& o) {
  const auto overlap_samples = static_cast<std::size_t>(std::llround(o.overlap * static_cast<double>(o.segment_length)));
  return std::max<std::size_t>(1, o.segment_length - overlap_samples);
}

void check_options(const WelchOptions& o, std::size_t record, double sample_period_s) {
  if (!(sample_period_s > 0.0)) throw std::invalid_argument("Welch: the sample period must be positive");
  if (!(o.overlap >= 0.0 && o.overlap < 1.0)) {
    throw std::invalid_argument("Welch: the overlap must be in [0, 1), got " + std::to_string(o.overlap));
  }
  if (o.segment_length < 4) {
    throw std::invalid_argument("Welch: a segment of " + std::to_string(o.segment_length) +
                                " samples is too short; use at least 4");
  }
  if (o.segment_length > record) {
    throw std::invalid_argument("Welch: the segment of " + std::to_string(o.segment_length) +
                                " samples is longer than the record of " + std::to_string(record) +
                                " samples; shorten the segment or record longer");
  }
  const std::size_t segments = (record - o.segment_length) / segment_step(o) + 1;
  if (segments < 2) {
    throw std::invalid_argument("Welch: a record of " + std::to_string(record) + " samples gives 1 segment of " +
                                std::to_string(o.segment_length) +
                                " samples; coherence needs at least 2 (segment_length ≤ " +
                                std::to_string(record / 2) + " without overlap)");
  }
}

}  // namespace

CrossSpectra cross_spectra(std::span<const std::span<const double>> signals, double sample_period_s,
                           const WelchOptions& options) {
  if (signals.empty()) throw std::invalid_argument("Welch: no signal given");
  const std::size_t record = signals.front().size();
  for (std::size_t i = 1; i < signals.size(); ++i) {
    if (signals[i].size() != record) {
      throw std::invalid_argument("Welch: signal " + std::to_string(i) + " has " + std::to_string(signals[i].size()) +
                                  " samples, signal 0 has " + std::to_string(record) + "; they must be equally long");
    }
  }
  check_options(options, record, sample_period_s);

  const std::size_t n = options.segment_length;
  const std::size_t m = signals.size();
  const std::size_t step = segment_step(options);
  const std::vector<double> w = make_window(options.window, n);
  const double w_energy = std::inner_product(w.begin(), w.end(), w.begin(), 0.0);
  RealDft dft(n);
  const std::size_t bins = dft.bins();

  CrossSpectra cs;
  cs.signals = m;
  cs.s.assign(m * m, std::vector<std::complex<double>>(bins, 0.0));
  std::vector<std::vector<std::complex<double>>> x(m, std::vector<std::complex<double>>(bins));
  std::vector<double> seg(n);
  std::size_t segments = 0;
  for (std::size_t start = 0; start + n <= record; start += step, ++segments) {
    for (std::size_t i = 0; i < m; ++i) {
      const std::span<const double> s = signals[i].subspan(start, n);
      const double mean = options.detrend == Detrend::mean ? std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(n) : 0.0;
      for (std::size_t j = 0; j < n; ++j) seg[j] = (s[j] - mean) * w[j];
      dft.transform(seg, x[i]);
    }
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t j = 0; j < m; ++j) {
        auto& acc = cs.s[i * m + j];
        for (std::size_t k = 0; k < bins; ++k) acc[k] += std::conj(x[i][k]) * x[j][k];
      }
    }
  }
  cs.segments = segments;
  // One-sided density: 2/(f_s Σw²) per segment, DC and (even N) Nyquist counted once.
  const double fs = 1.0 / sample_period_s;
  const double scale = 1.0 / (fs * w_energy * static_cast<double>(segments));
  for (auto& s : cs.s) {
    for (std::size_t k = 0; k < bins; ++k) {
      const bool single = k == 0 || (n % 2 == 0 && k == n / 2);
      s[k] *= scale * (single ? 1.0 : 2.0);
    }
  }
  cs.f_hz.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) cs.f_hz[k] = static_cast<double>(k) * fs / static_cast<double>(n);
  return cs;
}

H1Estimate h1_welch(std::span<const double> u, std::span<const double> y, double sample_period_s,
                    std::size_t segment_length, double overlap, Window window) {
  WelchOptions o;
  o.segment_length = segment_length;
  o.overlap = overlap;
  o.window = window;
  return h1_welch(u, y, sample_period_s, o);
}

H1Estimate h1_welch(std::span<const double> u, std::span<const double> y, double sample_period_s,
                    const WelchOptions& options) {
  const std::span<const double> signals[] = {u, y};
  const CrossSpectra cs = cross_spectra(signals, sample_period_s, options);
  const auto& suu = cs(0, 0);
  const auto& syy = cs(1, 1);
  const auto& suy = cs(0, 1);
  H1Estimate e;
  e.segments = cs.segments;
  const std::size_t n = options.segment_length;
  const std::size_t last = (n % 2 == 0) ? n / 2 - 1 : n / 2;
  for (std::size_t k = 1; k <= last; ++k) {
    const double pu = suu[k].real();
    const double py = syy[k].real();
    e.response.f_hz.push_back(cs.f_hz[k]);
    const std::complex<double> h = pu > 0.0 ? suy[k] / pu : std::complex<double>(0.0);
    e.response.h.push_back(h);
    const double g = (pu > 0.0 && py > 0.0) ? std::min(1.0, std::norm(suy[k]) / (pu * py)) : 0.0;
    e.response.coherence.push_back(g);
    e.response.variance.push_back(g > 0.0 ? std::norm(h) * (1.0 - g) / (g * static_cast<double>(cs.segments))
                                          : std::numeric_limits<double>::infinity());
    e.suu.push_back(pu);
    e.syy.push_back(py);
    e.suy.push_back(suy[k]);
  }
  return e;
}

}  // namespace pneuma::analysis
