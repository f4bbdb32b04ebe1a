#include "pneuma/analysis/freqresp/loop_break.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "line_spectra.hpp"
#include "pneuma/analysis/freqresp/sine_correlation.hpp"

namespace pneuma::analysis {

namespace {

// Bins 1 … ⌈N/2⌉ − 1, as h1_welch reports.
std::size_t last_bin(const WelchOptions& o) {
  return o.segment_length % 2 == 0 ? o.segment_length / 2 - 1 : o.segment_length / 2;
}

double coherence(const CrossSpectra& cs, std::size_t i, std::size_t j, std::size_t k) {
  const double pi = cs(i, i)[k].real();
  const double pj = cs(j, j)[k].real();
  return (pi > 0.0 && pj > 0.0) ? std::min(1.0, std::norm(cs(i, j)[k]) / (pi * pj)) : 0.0;
}

// G = sign · S_{0b}/S_{0a} on the reported bins, coherence min(γ²_0a, γ²_0b).
FrequencyResponse cross_ratio(const CrossSpectra& cs, std::size_t a, std::size_t b, double sign, std::size_t last) {
  FrequencyResponse r;
  for (std::size_t k = 1; k <= last; ++k) {
    r.f_hz.push_back(cs.f_hz[k]);
    const std::complex<double> den = cs(0, a)[k];
    r.h.push_back(std::abs(den) > 0.0 ? sign * cs(0, b)[k] / den : std::complex<double>(0.0));
    r.coherence.push_back(a == 0 ? coherence(cs, 0, b, k) : std::min(coherence(cs, 0, a, k), coherence(cs, 0, b, k)));
  }
  return r;
}

void set_coherence(FrequencyResponse& r, const Eigen::VectorXd& g) { r.coherence.assign(g.data(), g.data() + g.size()); }

void check_same_length(std::span<const double> a, std::span<const double> b, const char* what) {
  if (a.size() != b.size()) {
    throw std::invalid_argument(std::string(what) + ": the signals have " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " samples; they must be equally long");
  }
}

}  // namespace

LoopBreakEstimate loop_break_welch(std::span<const double> d, std::span<const double> e, std::span<const double> v,
                                   double sample_period_s, const WelchOptions& options) {
  const std::span<const double> signals[] = {d, e, v};
  const CrossSpectra cs = cross_spectra(signals, sample_period_s, options);
  const std::size_t last = last_bin(options);
  LoopBreakEstimate out;
  out.loop_gain = cross_ratio(cs, 2, 1, -1.0, last);
  out.sensitivity = cross_ratio(cs, 0, 2, 1.0, last);
  out.complementary = cross_ratio(cs, 0, 1, -1.0, last);
  return out;
}

LoopBreakEstimate loop_break_periodic(std::span<const double> d, std::span<const double> e, std::span<const double> v,
                                      const PeriodicLayout& layout, double sample_period_s) {
  detail::check_layout(layout, d.size(), "d");
  detail::check_layout(layout, e.size(), "e");
  detail::check_layout(layout, v.size(), "v");
  const std::vector<double> f_hz = detail::line_frequencies(layout, sample_period_s);
  const Eigen::MatrixXcd dl = detail::line_spectra(d, layout);
  const Eigen::MatrixXcd el = detail::line_spectra(e, layout);
  const Eigen::MatrixXcd vl = detail::line_spectra(v, layout);
  const Eigen::VectorXd g_de = detail::period_coherence(dl, el);
  const Eigen::VectorXd g_dv = detail::period_coherence(dl, vl);
  LoopBreakEstimate out;
  out.loop_gain = detail::ratio_of_means(el, vl, f_hz, -1.0);
  set_coherence(out.loop_gain, g_de.cwiseMin(g_dv));
  out.sensitivity = detail::ratio_of_means(vl, dl, f_hz);
  set_coherence(out.sensitivity, g_dv);
  out.complementary = detail::ratio_of_means(el, dl, f_hz, -1.0);
  set_coherence(out.complementary, g_de);
  return out;
}

LoopBreakEstimate loop_break_stepped(const SteppedSine& excitation, std::span<const double> d,
                                     std::span<const double> e, std::span<const double> v) {
  for (std::span<const double> x : {d, e, v}) {
    if (x.size() < excitation.total_samples()) {
      throw std::invalid_argument("stepped-sine loop estimate: a signal has " + std::to_string(x.size()) +
                                  " samples; the stepped-sine record needs " +
                                  std::to_string(excitation.total_samples()));
    }
  }
  const double t = excitation.sample_period_s();
  std::vector<SineStep> steps(excitation.steps().begin(), excitation.steps().end());
  std::sort(steps.begin(), steps.end(), [](const SineStep& a, const SineStep& b) { return a.f_hz < b.f_hz; });
  LoopBreakEstimate out;
  for (const SineStep& step : steps) {
    if (!out.loop_gain.f_hz.empty() && step.f_hz <= out.loop_gain.f_hz.back()) continue;
    const auto window = [&](std::span<const double> x) {
      return fit_sine(x.subspan(static_cast<std::size_t>(step.measure_start), step.measure_samples), step.f_hz, t);
    };
    const SineFit fd = window(d);
    const SineFit fe = window(e);
    const SineFit fv = window(v);
    const double m = static_cast<double>(step.measure_samples);
    const auto rel = [m](const SineFit& f) { return 4.0 * f.residual_variance / (m * std::norm(f.c)); };
    const auto add = [&](FrequencyResponse& r, std::complex<double> h, double g, double relative_variance) {
      r.f_hz.push_back(step.f_hz);
      r.h.push_back(h);
      r.coherence.push_back(g);
      r.variance.push_back(std::norm(h) * relative_variance);
    };
    add(out.loop_gain, -fe.c / fv.c, fd.fraction * std::min(fe.fraction, fv.fraction), rel(fe) + rel(fv));
    add(out.sensitivity, fv.c / fd.c, fd.fraction * fv.fraction, rel(fv) + rel(fd));
    add(out.complementary, -fe.c / fd.c, fd.fraction * fe.fraction, rel(fe) + rel(fd));
  }
  return out;
}

FrequencyResponse instrumented_transfer_welch(std::span<const double> d, std::span<const double> a,
                                              std::span<const double> b, double sample_period_s,
                                              const WelchOptions& options) {
  const std::span<const double> signals[] = {d, a, b};
  const CrossSpectra cs = cross_spectra(signals, sample_period_s, options);
  return cross_ratio(cs, 1, 2, 1.0, last_bin(options));
}

FrequencyResponse instrumented_transfer_periodic(std::span<const double> d, std::span<const double> a,
                                                 std::span<const double> b, const PeriodicLayout& layout,
                                                 double sample_period_s) {
  detail::check_layout(layout, d.size(), "d");
  detail::check_layout(layout, a.size(), "a");
  detail::check_layout(layout, b.size(), "b");
  const Eigen::MatrixXcd dl = detail::line_spectra(d, layout);
  const Eigen::MatrixXcd al = detail::line_spectra(a, layout);
  const Eigen::MatrixXcd bl = detail::line_spectra(b, layout);
  FrequencyResponse r = detail::ratio_of_means(bl, al, detail::line_frequencies(layout, sample_period_s));
  set_coherence(r, detail::period_coherence(dl, al).cwiseMin(detail::period_coherence(dl, bl)));
  return r;
}

ClosedLoopEstimates closed_loop_welch(std::span<const double> r, std::span<const double> f_ref,
                                      std::span<const double> f, double sample_period_s, const WelchOptions& options) {
  check_same_length(r, f_ref, "closed-loop estimate");
  ClosedLoopEstimates out;
  out.h1 = h1_welch(f_ref, f, sample_period_s, options).response;
  out.instrumented = instrumented_transfer_welch(r, f_ref, f, sample_period_s, options);
  return out;
}

ClosedLoopEstimates closed_loop_periodic(std::span<const double> r, std::span<const double> f_ref,
                                         std::span<const double> f, const PeriodicLayout& layout,
                                         double sample_period_s) {
  ClosedLoopEstimates out;
  out.instrumented = instrumented_transfer_periodic(r, f_ref, f, layout, sample_period_s);
  // H1 with segment = period and a rectangular window: Σ F_r,p* F_p / Σ |F_r,p|².
  const Eigen::MatrixXcd ul = detail::line_spectra(f_ref, layout);
  const Eigen::MatrixXcd yl = detail::line_spectra(f, layout);
  out.h1.f_hz = out.instrumented.f_hz;
  for (Eigen::Index k = 0; k < ul.cols(); ++k) out.h1.h.push_back(ul.col(k).dot(yl.col(k)) / ul.col(k).squaredNorm());
  set_coherence(out.h1, detail::period_coherence(ul, yl));
  return out;
}

namespace {

FrequencyResponse map_loop_gain(const FrequencyResponse& loop_gain, bool complementary) {
  loop_gain.validate();
  FrequencyResponse r = loop_gain;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const std::complex<double> s = 1.0 / (1.0 + loop_gain.h[i]);
    r.h[i] = complementary ? loop_gain.h[i] * s : s;
    if (!r.variance.empty()) r.variance[i] = loop_gain.variance[i] * std::norm(s) * std::norm(s);
  }
  return r;
}

}  // namespace

FrequencyResponse complementary_from_loop_gain(const FrequencyResponse& loop_gain) {
  return map_loop_gain(loop_gain, true);
}

FrequencyResponse sensitivity_from_loop_gain(const FrequencyResponse& loop_gain) {
  return map_loop_gain(loop_gain, false);
}

}  // namespace pneuma::analysis
