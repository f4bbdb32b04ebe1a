// Bookkeeping every valve driver shares: the 8 valves' order, their safe state, and a
// counter of state changes (what wears a solenoid valve and what the issue's "switches per
// second per valve" counts: a pulse is two changes).
// Valve order: [m1 inlet, m1 exhaust, m2 inlet, m2 exhaust, …, m4 exhaust]; true = open.
#pragma once

#include <array>
#include <cstdint>

namespace pneuma::model {

using Valves = std::array<bool, 8>;

/// exhaust: inlets shut, exhausts open (the muscles go slack); hold: everything shut.
inline Valves safe_valves(bool exhaust) {
  Valves v{};
  for (int k = 1; k < 8; k += 2) v[k] = exhaust;
  return v;
}

class SwitchCounter {
 public:
  void reset() {
    last_.fill(false);
    count_.fill(0);
  }
  void count(const Valves& v) {
    for (int k = 0; k < 8; ++k) {
      if (v[k] != last_[k]) ++count_[k];
      last_[k] = v[k];
    }
  }
  const std::array<std::int64_t, 8>& switches() const { return count_; }

 private:
  Valves last_{};
  std::array<std::int64_t, 8> count_{};
};

}  // namespace pneuma::model
