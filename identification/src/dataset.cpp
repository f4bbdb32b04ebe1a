#include "pneuma/base/text.hpp"
#include "pneuma/ident/dataset.hpp"

#include <algorithm>
#include <cmath>

#include "pneuma/ident/filters.hpp"

namespace pneuma::ident {

std::vector<std::string> needed_columns(const DataOptions& o) {
  std::vector<std::string> v{o.time_column};
  for (const auto& [role, ch] : o.channels)
    if (std::find(v.begin(), v.end(), ch.column) == v.end()) v.push_back(ch.column);
  return v;
}

Experiment make_experiment(const CsvTable& table, const DataOptions& o, std::size_t min_samples) {
  if (!(o.time_scale > 0.0 && std::isfinite(o.time_scale)))
    throw InputError(located(table.file, 0, 0, "the time column's scale is " + format_number(o.time_scale, 9) +
                                                   ": it must be a positive number of seconds per unit"));
  Experiment e;
  e.file = table.file;
  const auto& tcol = table.column(o.time_column);
  const int tfield = table.find(o.time_column) + 1;
  std::size_t first = table.rows(), last = 0;
  for (std::size_t i = 0; i < table.rows(); ++i) {
    const double t = o.time_scale * tcol[i];
    if (i > 0 && !(tcol[i] > tcol[i - 1]))
      throw InputError(located(table.file, table.lines[i], tfield,
                               "time does not increase: " + format_number(tcol[i], 9) + " after " + format_number(tcol[i - 1], 9) +
                                   " on line " + std::to_string(table.lines[i - 1]) +
                                   " (rows must be in strictly increasing time)"));
    if (t >= o.t_begin && t <= o.t_end) {
      first = std::min(first, i);
      last = i;
    }
  }
  if (first > last || last - first + 1 < min_samples)
    throw InputError(located(table.file, 0, 0,
                             "the time range [" + format_number(o.t_begin, 9) + ", " + format_number(o.t_end, 9) + "] s holds " +
                                 std::to_string(first > last ? 0 : last - first + 1) + " samples; at least " +
                                 std::to_string(min_samples) + " are needed"));
  std::vector<double> t(tcol.begin() + first, tcol.begin() + last + 1);
  for (double& v : t) v *= o.time_scale;
  const std::size_t n = t.size();
  std::vector<double> steps(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) steps[i] = t[i + 1] - t[i];
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double dt_med = sorted[sorted.size() / 2];

  std::map<std::string, std::vector<double>> raw;
  for (const auto& [role, ch] : o.channels) {
    const auto& c = table.column(ch.column);
    auto& v = raw[role];
    v.assign(c.begin() + first, c.begin() + last + 1);
    for (double& x : v) x = ch.scale * x + ch.offset;
  }
  if (o.resample_s > 0.0) {
    // counted in double first: a period far below the record's step asks for more samples
    // than memory holds (1 ns over a second is a billion) or than a size_t counts (1e-300 s)
    const double count = std::floor((t.back() - t.front()) / o.resample_s + 1e-9) + 1.0;
    const double most = kMaxUpsampling * static_cast<double>(n);
    if (!(count <= most))
      throw InputError(located(table.file, 0, 0, "resampling at " + format_number(o.resample_s, 9) + " s gives " +
                                                     format_number(count, 3) + " samples of " + std::to_string(n) +
                                                     "; at most " + format_number(most, 9) + " (" +
                                                     format_number(kMaxUpsampling, 9) +
                                                     " per sample of the record): give a longer period"));
    const auto m = static_cast<std::size_t>(count);
    if (m < min_samples)
      throw InputError(located(table.file, 0, 0, "resampling at " + format_number(o.resample_s, 9) + " s leaves " +
                                                     std::to_string(m) + " samples; at least " +
                                                     std::to_string(min_samples) + " are needed"));
    std::vector<double> tn(m);
    for (std::size_t k = 0; k < m; ++k) tn[k] = std::min(t.back(), t.front() + static_cast<double>(k) * o.resample_s);
    for (auto& [role, v] : raw) v = interpolate(t, v, tn);
    e.t = std::move(tn);
    e.dt = o.resample_s;
  } else {
    const double tol = 1e-6 * dt_med + 1e-9;
    for (std::size_t i = 0; i < steps.size(); ++i)
      if (std::abs(steps[i] - dt_med) > std::max(tol, 1e-3 * dt_med))
        throw InputError(located(table.file, table.lines[first + i + 1], tfield,
                                 "irregular time step: " + format_number(steps[i], 9) + " s where the record steps " +
                                     format_number(dt_med, 9) + " s (give a resampling period, --resample)"));
    e.t = std::move(t);
    e.dt = dt_med;
  }
  if (o.lowpass_hz > 0.0) {
    if (o.lowpass_hz >= 0.5 / e.dt)
      throw InputError(located(table.file, 0, 0, "low-pass cutoff " + format_number(o.lowpass_hz, 9) +
                                                     " Hz is not below the Nyquist frequency " + format_number(0.5 / e.dt, 9) +
                                                     " Hz"));
    for (auto& [role, v] : raw) v = lowpass_zero_phase(v, e.dt, o.lowpass_hz);
  }
  e.signal = std::move(raw);
  return e;
}

}  // namespace pneuma::ident
