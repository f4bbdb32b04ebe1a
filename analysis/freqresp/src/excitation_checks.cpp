#include "excitation_checks.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pneuma::analysis::detail {

std::string format_number(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

void check_sample_period(double sample_period_s, const char* who) {
  if (!(sample_period_s > 0.0) || !std::isfinite(sample_period_s)) {
    throw std::invalid_argument(std::string(who) + ": the sample period must be positive, got " +
                                format_number(sample_period_s) + " s");
  }
}

void check_band(double f_min_hz, double f_max_hz, double sample_period_s, const char* who) {
  const double nyquist_hz = 0.5 / sample_period_s;
  if (!(f_min_hz > 0.0) || !(f_max_hz > f_min_hz) || !(f_max_hz < nyquist_hz)) {
    throw std::invalid_argument(std::string(who) + ": the band [" + format_number(f_min_hz) + ", " +
                                format_number(f_max_hz) + "] Hz must satisfy 0 < f_min < f_max < Nyquist = " +
                                format_number(nyquist_hz) + " Hz (sample period " + format_number(sample_period_s) +
                                " s)");
  }
}

void check_frequency(double f_hz, double sample_period_s, const char* who) {
  const double nyquist_hz = 0.5 / sample_period_s;
  if (!(f_hz > 0.0) || !(f_hz < nyquist_hz)) {
    throw std::invalid_argument(std::string(who) + ": the frequency " + format_number(f_hz) +
                                " Hz must lie in (0, Nyquist = " + format_number(nyquist_hz) + " Hz)");
  }
}

}  // namespace pneuma::analysis::detail
