#include "pneuma/analysis/freqresp/window.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pneuma::analysis {

std::vector<double> make_window(Window window, std::size_t n) {
  if (n == 0) throw std::invalid_argument("make_window: the window length must be at least 1");
  std::vector<double> w(n, 1.0);
  if (window == Window::hann) {
    for (std::size_t i = 0; i < n; ++i) {
      w[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n));
    }
  }
  return w;
}

std::string_view to_string(Window window) {
  switch (window) {
    case Window::rectangular: return "rectangular";
    case Window::hann: return "hann";
  }
  return "unknown";
}

}  // namespace pneuma::analysis
