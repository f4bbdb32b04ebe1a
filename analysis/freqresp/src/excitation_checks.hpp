// Argument checks shared by the excitation generators, with messages that name the limit.
#pragma once

#include <string>

namespace pneuma::analysis::detail {

/// Throws unless sample_period_s > 0.
void check_sample_period(double sample_period_s, const char* who);

/// Throws unless 0 < f_min_hz < f_max_hz < 1/(2 T), naming the band and the Nyquist frequency.
void check_band(double f_min_hz, double f_max_hz, double sample_period_s, const char* who);

/// Throws unless 0 < f_hz < 1/(2 T).
void check_frequency(double f_hz, double sample_period_s, const char* who);

std::string format_number(double x);

}  // namespace pneuma::analysis::detail
