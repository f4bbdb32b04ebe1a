// Data windows for Welch averaging, in their periodic (DFT-even) form w[n], n = 0 … N−1,
// the form scipy.signal.get_window returns by default, so a Hann window's DFT has exactly
// three non-zero bins.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace pneuma::analysis {

enum class Window { rectangular, hann };

/// w[n] for n = 0 … n−1; hann: 0.5 − 0.5 cos(2πn/N).
std::vector<double> make_window(Window window, std::size_t n);

std::string_view to_string(Window window);

}  // namespace pneuma::analysis
