// One experiment: the columns a model needs, taken from a CSV table, scaled to SI,
// restricted to a time range, checked (time strictly increasing and regular, enough
// samples), optionally resampled onto a regular grid and low-pass filtered (zero phase).
#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "pneuma/base/csv_table.hpp"

namespace pneuma::ident {

/// A signal of the model read from a column: value = scale · column + offset.
struct Channel {
  std::string column;
  double scale = 1.0;
  double offset = 0.0;
};

struct DataOptions {
  std::string time_column = "t";
  double time_scale = 1.0;                  ///< to seconds
  std::map<std::string, Channel> channels;  ///< model role ("x", "f", "u", "y") → column
  double t_begin = -std::numeric_limits<double>::infinity();
  double t_end = std::numeric_limits<double>::infinity();
  double resample_s = 0.0;  ///< > 0: linear interpolation onto this period
  double lowpass_hz = 0.0;  ///< > 0: 2nd-order Butterworth run forward and backward
};

struct Experiment {
  std::string file;
  double dt = 0.0;  ///< sample period [s]
  std::vector<double> t;
  std::map<std::string, std::vector<double>> signal;  ///< by role
  std::size_t size() const { return t.size(); }
  const std::vector<double>& at(const std::string& role) const { return signal.at(role); }
};

/// Resampling makes at most this many samples per sample of the record in the range.
inline constexpr double kMaxUpsampling = 1000.0;

/// The columns `o` names, out of `table`. InputError (FILE:LINE:COL) on a missing column,
/// a time that does not increase, an irregular step (unless resampling), fewer than
/// `min_samples` samples in the range, a resampling period that would make more than
/// kMaxUpsampling samples per sample, a time scale that is not positive.
Experiment make_experiment(const CsvTable& table, const DataOptions& o, std::size_t min_samples = 10);

/// The columns of `o` that a table must have.
std::vector<std::string> needed_columns(const DataOptions& o);

}  // namespace pneuma::ident
