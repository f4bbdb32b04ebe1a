// Helpers shared by the control graph tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "graph_fixture.hpp"

namespace pneuma::control_test {

/// Replace every "{{key}}" in `text`.
inline std::string fill(std::string text, const std::vector<std::pair<std::string, std::string>>& kv) {
  for (const auto& [k, v] : kv) {
    const std::string key = "{{" + k + "}}";
    for (auto p = text.find(key); p != std::string::npos; p = text.find(key, p)) text.replace(p, key.size(), v);
  }
  return text;
}

/// max |column − value| over samples with t in [t0, t1].
inline double max_abs_error(const testing::Run& r, const std::string& col, double value, double t0, double t1) {
  const auto& c = r.column(col);
  double worst = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= t0 && r.t[i] <= t1) worst = std::max(worst, std::abs(c[i] - value));
  return worst;
}

/// First time the column exceeds `level`, or −1.
inline double first_time_above(const testing::Run& r, const std::string& col, double level) {
  const auto& c = r.column(col);
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (c[i] > level) return r.t[i];
  return -1;
}

inline std::size_t index_at(const testing::Run& r, double t) {
  return static_cast<std::size_t>(std::lower_bound(r.t.begin(), r.t.end(), t - 1e-12) - r.t.begin());
}

}  // namespace pneuma::control_test
